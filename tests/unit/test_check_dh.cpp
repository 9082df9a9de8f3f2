// puma check-dh's guard (lib/puma560/model_check): the shipped data file passes; a one-digit change
// in any DH entry and in any inertial parameter is caught and named. Each mutation changes
// the last significant digit of the entry's shortest decimal form (0.4318 -> 0.4319,
// 0.000291 -> 0.000292, 0 -> 1, -90 -> -91), the smallest edit a typo makes.
#include <algorithm>
#include <charconv>
#include <regex>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "puma560/model/model.hpp"
#include "puma560/model_check/check_dh.hpp"

namespace {

using puma::check_dh;
using puma::DhCheckDifference;
using puma::DhCheckGroup;
using puma::DhCheckReport;

const std::string kFile = "lib/puma560/model/puma560_akb.json";

DhCheckReport check(const std::string& text) {
  return check_dh(text, kFile, puma::reference_entries(), "reference");
}

const DhCheckGroup& group(const DhCheckReport& r, const std::string& name) {
  for (const DhCheckGroup& g : r.groups)
    if (g.name == name) return g;
  throw std::runtime_error("no group " + name);
}

// x with the last significant digit of its shortest decimal form changed by one.
double one_digit_change(double x) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::fixed);
  std::string s(buf, res.ptr);
  for (std::size_t i = s.size(); i-- > 0;) {
    if (s[i] >= '0' && s[i] <= '9') {
      s[i] = s[i] == '9' ? '8' : static_cast<char>(s[i] + 1);
      break;
    }
  }
  return std::stod(s);
}

// The embedded data file with the leaf at JSON pointer `pointer` given a one-digit change.
std::string mutated(const std::string& pointer, double* old_value = nullptr,
                    double* new_value = nullptr) {
  nlohmann::json j = nlohmann::json::parse(puma::embedded_model_json());
  const nlohmann::json::json_pointer ptr(pointer);
  const double v = j.at(ptr).get<double>();
  const double w = one_digit_change(v);
  if (old_value) *old_value = v;
  if (new_value) *new_value = w;
  j[ptr] = w;
  return j.dump(2);
}

std::vector<std::string> dh_pointers() {
  std::vector<std::string> p;
  for (int i = 0; i < puma::kDof; ++i)
    for (const char* k : {"alpha_prev_deg", "a_prev_m", "d_m"})
      p.push_back("/joints/" + std::to_string(i) + "/dh/" + k);
  return p;
}

std::vector<std::string> inertial_pointers() {
  std::vector<std::string> p;
  for (int i = 0; i < puma::kDof; ++i) {
    const std::string j = "/joints/" + std::to_string(i);
    p.push_back(j + "/link/mass_kg");
    for (int k = 0; k < 3; ++k) p.push_back(j + "/link/com_m/" + std::to_string(k));
    for (const char* k : {"xx", "yy", "zz", "xy", "xz", "yz"})
      p.push_back(j + "/link/inertia_com_kg_m2/" + k);
    p.push_back(j + "/motor/inertia_kg_m2");
    p.push_back(j + "/motor/gear_ratio");
  }
  return p;
}

// "/joints/2/dh/a_prev_m" -> "joints[2].dh.a_prev_m", the key spelling of the report: an
// index segment in brackets, the others joined by dots.
std::string report_key(const std::string& pointer) {
  std::string key = std::regex_replace(pointer.substr(1), std::regex("/([0-9]+)"), "[$1]");
  std::replace(key.begin(), key.end(), '/', '.');
  return key;
}

// After a one-digit change of `ptr` to `after`: the report fails, and its values group holds
// exactly one difference, named after `ptr`, whose actual value is `after`.
::testing::AssertionResult values_name_the_change(const DhCheckReport& r, const std::string& ptr,
                                                  double after) {
  if (r.pass()) return ::testing::AssertionFailure() << "the report passes";
  const DhCheckGroup& values = group(r, "values");
  if (values.differences.size() != 1)
    return ::testing::AssertionFailure() << values.differences.size() << " differences, not 1";
  const DhCheckDifference& d = values.differences[0];
  if (d.key.rfind(report_key(ptr), 0) != 0)
    return ::testing::AssertionFailure() << "the difference is named " << d.key;
  if (d.actual != after)
    return ::testing::AssertionFailure() << "actual " << d.actual << ", not " << after;
  return ::testing::AssertionSuccess();
}

TEST(CheckDh, OneDigitChangeHelperChangesExactlyTheLastSignificantDigit) {
  EXPECT_EQ(one_digit_change(0.4318), 0.4319);
  EXPECT_EQ(one_digit_change(291e-6), 292e-6);
  EXPECT_EQ(one_digit_change(0.0), 1.0);
  EXPECT_EQ(one_digit_change(-90.0), -91.0);
  EXPECT_EQ(one_digit_change(107.815), 107.816);
  EXPECT_EQ(one_digit_change(0.0129), 0.0128);
}

TEST(CheckDh, ShippedDataFilePassesEveryGroup) {
  const DhCheckReport r = check(std::string(puma::embedded_model_json()));
  ASSERT_EQ(r.groups.size(), 4u);
  for (const DhCheckGroup& g : r.groups) {
    EXPECT_TRUE(g.ran && g.pass) << g.name << ": " << g.summary;
    EXPECT_GT(g.compared, 0) << g.name;
  }
  EXPECT_TRUE(r.pass());
  EXPECT_EQ(group(r, "values").compared, static_cast<int>(puma::reference_entries().size()));
}

// The reference is typed independently of the data file; its DH part is also SPEC Table 1.1.
TEST(CheckDh, ReferenceDhPartIsSpecTable11) {
  const double alpha[6] = {0, -90, 0, 90, -90, 90};
  const double a[6] = {0, 0, 0.4318, -0.0203, 0, 0};
  const double d[6] = {0, 0.2435, -0.0934, 0.4331, 0, 0};
  int found = 0;
  for (const puma::DataEntry& e : puma::reference_entries())
    for (int i = 0; i < 6; ++i) {
      const std::string p = "joints[" + std::to_string(i) + "].dh.";
      if (e.key == p + "alpha_prev_deg") {
        EXPECT_EQ(e.value, alpha[i]) << e.key;
        ++found;
      }
      if (e.key == p + "a_prev_m") {
        EXPECT_EQ(e.value, a[i]) << e.key;
        ++found;
      }
      if (e.key == p + "d_m") {
        EXPECT_EQ(e.value, d[i]) << e.key;
        ++found;
      }
    }
  EXPECT_EQ(found, 18);
}

// Every DH entry: the values diff names it, and, independently of the reference typing, the
// kinematics see it: either the structure check rejects the file or FK at the named poses or
// the singular loci differ from the hand values.
TEST(CheckDh, EveryOneDigitChangeOfADhEntryIsCaughtAndNamed) {
  for (const std::string& ptr : dh_pointers()) {
    SCOPED_TRACE(ptr);
    double before = 0, after = 0;
    const DhCheckReport r = check(mutated(ptr, &before, &after));
    ASSERT_TRUE(values_name_the_change(r, ptr, after));
    EXPECT_EQ(group(r, "values").differences[0].reference, before);
    const bool kinematics_see_it = !group(r, "data_file").pass || !group(r, "named_poses").pass ||
                                   !group(r, "singular_factors").pass;
    EXPECT_TRUE(kinematics_see_it);
  }
}

// Each kinematic group on its own, not "some group failed": the named-pose group failing on
// every DH change once hid a singular-factor tolerance loosened from 1e-12 to 1e-4. Every arm
// length (a2, a3, d2, d3, d4) moved by 1e-9 m, far below a typo but far above the groups'
// 1e-12 tolerances, must fail the named poses AND the singular factors, each with its own
// differences: a loosened tolerance in either group (to 1e-9 or more) is caught here.
TEST(CheckDh, EachKinematicGroupAloneCatchesAnArmLengthOffByANanometre) {
  for (const char* ptr : {"/joints/2/dh/a_prev_m", "/joints/3/dh/a_prev_m", "/joints/1/dh/d_m",
                          "/joints/2/dh/d_m", "/joints/3/dh/d_m"}) {
    SCOPED_TRACE(ptr);
    nlohmann::json j = nlohmann::json::parse(puma::embedded_model_json());
    const nlohmann::json::json_pointer at(ptr);
    j[at] = j.at(at).get<double>() + 1e-9;
    const DhCheckReport r = check(j.dump(2));
    ASSERT_TRUE(group(r, "data_file").pass) << group(r, "data_file").summary;
    for (const char* name : {"values", "named_poses", "singular_factors"}) {
      const DhCheckGroup& g = group(r, name);
      EXPECT_TRUE(g.ran) << name;
      EXPECT_FALSE(g.pass) << name << " did not see a 1e-9 m change: " << g.summary;
      EXPECT_FALSE(g.differences.empty()) << name;
      EXPECT_LE(g.tolerance, 1e-12) << name;
      // The deviation is of the size of the change, not of rounding: the group measures it.
      EXPECT_GT(g.worst_deviation, 1e-11) << name;
      EXPECT_LT(g.worst_deviation, 1e-6) << name;
    }
  }
}

// The singular-factor group's loci on their own: the elbow angle atan2(d4, a3) sees d4 and
// a3, the shoulder cylinder |d2 + d3| sees d2 and d3, and the group names the locus.
TEST(CheckDh, TheSingularFactorGroupNamesTheLocusAnArmLengthMoves) {
  struct Case {
    const char* ptr;
    const char* locus;
  };
  for (const Case& c : {Case{"/joints/3/dh/d_m", "elbow"}, Case{"/joints/3/dh/a_prev_m", "elbow"},
                        Case{"/joints/2/dh/d_m", "shoulder"}, Case{"/joints/1/dh/d_m", "shoulder"},
                        Case{"/joints/2/dh/a_prev_m", "shoulder locus"}}) {
    SCOPED_TRACE(c.ptr);
    nlohmann::json j = nlohmann::json::parse(puma::embedded_model_json());
    const nlohmann::json::json_pointer at(c.ptr);
    j[at] = j.at(at).get<double>() + 1e-6;
    const DhCheckReport r = check(j.dump(2));
    const DhCheckGroup& g = group(r, "singular_factors");
    ASSERT_FALSE(g.pass);
    bool named = false;
    for (const auto& d : g.differences) named = named || d.key.find(c.locus) != std::string::npos;
    EXPECT_TRUE(named) << "no difference names the " << c.locus << " locus";
  }
}

TEST(CheckDh, EveryOneDigitChangeOfAnInertialParameterIsCaughtAndNamed) {
  int rejected_by_loader = 0;
  const std::vector<std::string> pointers = inertial_pointers();
  for (const std::string& ptr : pointers) {
    SCOPED_TRACE(ptr);
    double before = 0, after = 0;
    const DhCheckReport r = check(mutated(ptr, &before, &after));
    EXPECT_TRUE(values_name_the_change(r, ptr, after));
    EXPECT_NE(before, after);
    rejected_by_loader += group(r, "data_file").pass ? 0 : 1;
  }
  // Some changes (a product of inertia 0 -> 1 kg m^2) also make the tensor non-physical.
  EXPECT_LT(rejected_by_loader, static_cast<int>(pointers.size()));
}

TEST(CheckDh, MutatedFileAgainstItselfAsReferencePasses) {
  const std::string text = mutated("/joints/2/dh/a_prev_m");
  const DhCheckReport r = check_dh(text, "calibrated.json",
                                   puma::data_entries(text, "calibrated.json"), "calibrated.json");
  // The values match the new reference, and the hand values follow the reference's lengths.
  EXPECT_TRUE(r.pass());
}

TEST(CheckDh, MissingEntryIsReportedNotIgnored) {
  nlohmann::json j = nlohmann::json::parse(puma::embedded_model_json());
  j["joints"][3]["link"].erase("mass_kg");
  const DhCheckReport r = check(j.dump());
  EXPECT_FALSE(group(r, "data_file").pass);
  const DhCheckGroup& values = group(r, "values");
  ASSERT_EQ(values.differences.size(), 1u);
  EXPECT_EQ(values.differences[0].note, "missing from the file");
  EXPECT_FALSE(group(r, "named_poses").ran);
}

// Issue 18: with a_prev_m given twice, the check read the last one, so the file passed in one
// order; a key the loader does not read ("theta_offset_deg": 90) passed and changed nothing.
TEST(CheckDh, AKeyGivenTwiceIsAnErrorNamingItInEitherOrder) {
  const std::string text(puma::embedded_model_json());
  const std::string elbow = "\"a_prev_m\": 0.4318, ";
  const auto at = text.find(elbow);
  ASSERT_NE(at, std::string::npos);
  for (const char* first : {"\"a_prev_m\": 0.5, ", "\"a_prev_m\": 0.4318, "}) {
    std::string twice = text;
    twice.insert(at, first);
    try {
      (void)check(twice);
      ADD_FAILURE() << "accepted a_prev_m twice, first " << first;
    } catch (const puma::ModelError& e) {
      EXPECT_EQ(std::string(e.what()), kFile + ": key 'joints[2].dh.a_prev_m': duplicate key");
    }
    EXPECT_THROW((void)puma::data_entries(twice, kFile), puma::ModelError);
  }
}

TEST(CheckDh, AnUnknownKeyFailsTheDataFileGroupWithTheLoadersMessage) {
  for (const auto& [pointer, key] :
       {std::pair<std::string, std::string>{"/joints/1/dh/theta_offset_deg",
                                            "joints[1].dh.theta_offset_deg"},
        {"/payload_kg", "payload_kg"}}) {
    nlohmann::json j = nlohmann::json::parse(puma::embedded_model_json());
    j[nlohmann::json::json_pointer(pointer)] = 90;
    const DhCheckReport r = check(j.dump(2));
    EXPECT_FALSE(r.pass()) << key;
    const DhCheckGroup& file = group(r, "data_file");
    ASSERT_EQ(file.differences.size(), 1u) << key;
    EXPECT_NE(file.differences[0].note.find("key '" + key + "': unknown key"), std::string::npos)
        << file.differences[0].note;
    EXPECT_TRUE(group(r, "values").pass) << key;  // every reference entry is still compared
  }
}

// The adversarial pass's bypass: a top-level key spelled like a nested entry
// ("joints[2].link.mass_kg": 17.4) made the values group compare the decoy instead of the
// real, wrong, mass. Two entries that spell one key are an error naming it, in either order.
TEST(CheckDh, AKeySpelledLikeAnotherEntryIsAnErrorNotADecoy) {
  nlohmann::ordered_json wrong = nlohmann::ordered_json::parse(puma::embedded_model_json());
  const double true_mass = wrong["joints"][2]["link"]["mass_kg"].get<double>();
  wrong["joints"][2]["link"]["mass_kg"] = 4.9;
  for (const bool decoy_first : {true, false}) {
    nlohmann::ordered_json j;
    if (decoy_first) j["joints[2].link.mass_kg"] = true_mass;
    for (const auto& [k, v] : wrong.items()) j[k] = v;
    if (!decoy_first) j["joints[2].link.mass_kg"] = true_mass;
    try {
      (void)puma::data_entries(j.dump(2), kFile);
      ADD_FAILURE() << "the decoy was accepted, first: " << decoy_first;
    } catch (const puma::ModelError& e) {
      EXPECT_EQ(std::string(e.what()), kFile +
                                           ": key 'joints[2].link.mass_kg': given twice (a key "
                                           "holding '.', '[' or ']' spells another entry)");
    }
    EXPECT_THROW((void)check(j.dump(2)), puma::ModelError);
  }
}

TEST(CheckDh, TextThatIsNotJsonThrowsModelError) {
  EXPECT_THROW(check("{ \"format\": "), puma::ModelError);
}

}  // namespace

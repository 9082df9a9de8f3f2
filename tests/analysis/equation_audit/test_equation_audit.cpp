// The audit's classifications: each class is pinned by an equation whose status is known
// independently of the program (the printed (1.56) misplaces a parenthesis; (1.70) is the
// standard-DH column formula; (1.31) is Craig's shoulder solution...), so a change in an entry,
// the reference or the classifier that flips one of them fails here. Also: the committed
// proofs/errata.md equals the generated one, and the tests it cites exist.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include "audit_report.hpp"
#include "audit_run.hpp"
#include "program_options.hpp"

namespace {

using namespace puma::equation_audit;

const AuditContext& context() {
  static const AuditContext c = make_context(puma::analysis::load_model(""));
  return c;
}

// The result of one entry at the default seed.
EntryResult audit(const std::string& id, int samples = 100) {
  const std::vector<AuditEntry> all = all_entries();
  static std::vector<AuditEntry> keep;  // results point into their entry
  for (std::size_t i = 0; i < all.size(); ++i)
    if (all[i].id == id) {
      keep.push_back(all[i]);
      AuditSettings s;
      s.samples = samples;
      return audit_entry(context(), keep.back(), i, s);
    }
  ADD_FAILURE() << "no entry " << id;
  return {};
}

std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(EquationAudit, PrintedEq156IsATypoAndItsCorrectedFormPasses) {
  const EntryResult r = audit("(1.56)");
  EXPECT_EQ(r.classification, Classification::typo);
  EXPECT_EQ(r.printed_failures, r.samples);  // wrong at (almost) every pose
  EXPECT_EQ(r.corrected_failures, 0);
  EXPECT_LT(r.corrected_max_deviation, 1e-12);
}

TEST(EquationAudit, KnownTyposAreClassifiedAsTyposWithAPassingCorrection) {
  for (const char* id : {"(1.38)", "(1.48)", "(1.33)", "(D.17)", "(D.18)", "(D.19)", "(3.11)",
                         "(3.16)", "(3.25)", "(3.54)"}) {
    const EntryResult r = audit(id);
    EXPECT_EQ(r.classification, Classification::typo) << id;
    EXPECT_GT(r.printed_failures, 0) << id;
    EXPECT_EQ(r.corrected_failures, 0) << id;
  }
}

TEST(EquationAudit, SubstantiveErrorsAreClassifiedAsSuch) {
  for (const char* id : {"(1.70)", "(1.68)-(1.69)", "(1.76)", "(3.6)", "(3.21)", "(3.51)-(3.53)",
                         "(3.61)", "(3.65)"}) {
    const EntryResult r = audit(id);
    EXPECT_EQ(r.classification, Classification::substantive) << id;
    EXPECT_EQ(r.corrected_failures, 0) << id;
  }
  // (3.21) fails only in contact: about half the states are drawn in contact mode.
  const EntryResult r = audit("(3.21)", 200);
  EXPECT_GT(r.printed_failures, 50);
  EXPECT_LT(r.printed_failures, 150);
}

TEST(EquationAudit, KnownCorrectEquationsHold) {
  for (const char* id : {"(1.12)", "(1.13)", "(1.31)", "(1.36)", "(1.54)-(1.55)", "(1.66)-(1.67)",
                         "(D.2)", "(D.7)", "(3.43)", "(3.45)", "(3.48)", "(3.18)"}) {
    const EntryResult r = audit(id);
    EXPECT_EQ(r.classification, Classification::holds) << id;
    EXPECT_EQ(r.printed_failures, 0) << id;
    EXPECT_EQ(r.samples, 100) << id;
  }
}

TEST(EquationAudit, NotationOnlyDeviationsHoldUpToNotation) {
  for (const char* id : {"(1.14)", "(1.63)", "(D.16)", "(3.28)", "(3.55)"}) {
    const EntryResult r = audit(id);
    EXPECT_EQ(r.classification, Classification::holds_up_to_notation) << id;
  }
}

TEST(EquationAudit, ClassifierFlipsWhenThePrintedFormIsWrong) {
  // A synthetic entry: printed = reference + 1e-6 fails at tolerance 1e-9; without a correction it
  // is unresolved, with a passing correction it takes the declared class, and a printed form equal
  // to the reference holds.
  AuditEntry e;
  e.id = "(test)";
  e.reference = [](const AuditContext&, const AuditState& s) { return Eigen::VectorXd(s.q); };
  e.printed = [](const AuditContext&, const AuditState& s) {
    return Eigen::VectorXd(s.q.array() + 1e-6);
  };
  AuditSettings st;
  st.samples = 10;
  EXPECT_EQ(audit_entry(context(), e, 0, st).classification, Classification::unresolved);
  e.corrected = e.reference;
  e.failure_class = FailureClass::substantive;
  EXPECT_EQ(audit_entry(context(), e, 0, st).classification, Classification::substantive);
  e.printed = e.reference;
  EXPECT_EQ(audit_entry(context(), e, 0, st).classification, Classification::holds);
  e.notation_note = "a label";
  EXPECT_EQ(audit_entry(context(), e, 0, st).classification, Classification::holds_up_to_notation);
  EXPECT_EQ(deviation(Eigen::VectorXd::Constant(2, NAN), Eigen::VectorXd::Zero(2)), INFINITY);
}

TEST(EquationAudit, EveryNumberOfTheThreeRangesHasAnEntryAndNoneIsUnresolved) {
  AuditSettings s;
  s.samples = 50;
  const AuditResult r = run_audit(context(), all_entries(), s);
  for (const RangeCoverage& c : coverage(r)) {
    EXPECT_TRUE(c.missing.empty()) << c.name;
    EXPECT_EQ(c.numeric + c.definition + c.not_auditable, c.total) << c.name;
  }
  for (const EntryResult& x : r.results)
    EXPECT_NE(x.classification, Classification::unresolved) << x.entry->id;
}

TEST(EquationAudit, ResultsAreIdenticalForAnyThreadCount) {
  AuditSettings one, three;
  one.samples = three.samples = 20;
  three.threads = 3;
  EXPECT_EQ(audit_json(run_audit(context(), all_entries(), one)),
            audit_json(run_audit(context(), all_entries(), three)));
}

TEST(EquationAudit, RandomStatesKeepTheFormerSplitmixSequence) {
  // The first two draws of the audit's former hand-written splitmix64 for (seed 5, entry 2,
  // draw 9), mapped to q_1, q_2 in [-pi, pi).
  constexpr double pi = 3.14159265358979323846;
  auto q = [&](std::uint64_t bits) {
    return -pi + 2 * pi * (static_cast<double>(bits >> 11) * 0x1.0p-53);
  };
  const AuditState s = random_state(5, 2, 9);
  EXPECT_EQ(s.q(0), q(0x065eaf12633f32d8ULL));
  EXPECT_EQ(s.q(1), q(0xed46865502f433f7ULL));
  EXPECT_NE(random_state(5, 2, 10).q(0), s.q(0));
}

TEST(EquationAudit, CommittedErrataEqualsTheGeneratedFile) {
  AuditSettings s;  // the defaults of the command in the file's header: seed 1, 200 samples
  const std::string generated = errata_markdown(run_audit(context(), all_entries(), s));
  const std::string committed =
      slurp(std::filesystem::path(PUMA_SOURCE_DIR) / "proofs" / "errata.md");
  EXPECT_EQ(committed, generated)
      << "proofs/errata.md is out of date: run build/bin/equation_audit --errata proofs/errata.md";
}

TEST(EquationAudit, EveryCheckingTestNamedByAnEntryExists) {
  std::set<std::string> defined;
  const std::regex test_re(R"(TEST(?:_F)?\(\s*(\w+)\s*,\s*(\w+)\s*\))");
  for (const auto& f : std::filesystem::recursive_directory_iterator(
           std::filesystem::path(PUMA_SOURCE_DIR) / "tests")) {
    if (!f.is_regular_file() || f.path().extension() != ".cpp") continue;
    const std::string text = slurp(f.path());
    for (auto it = std::sregex_iterator(text.begin(), text.end(), test_re);
         it != std::sregex_iterator(); ++it)
      defined.insert((*it)[1].str() + "." + (*it)[2].str());
  }
  ASSERT_GT(defined.size(), 100u);
  for (const AuditEntry& e : all_entries())
    for (const std::string& t : e.tests)
      EXPECT_TRUE(defined.count(t)) << e.id << " names " << t << ", which is not a test";
}

}  // namespace

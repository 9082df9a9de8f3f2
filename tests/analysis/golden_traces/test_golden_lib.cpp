// The golden-set machinery on hand-made sets: the CSV reads back bit for bit and rejects
// malformed files; tolerances are safety x spread per window with a floor; the comparison
// flags a deviation above tolerance, a changed status and a shifted end time.
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "golden_compare.hpp"
#include "golden_set.hpp"
#include "golden_tolerance.hpp"
#include "support/error_message.hpp"

namespace {

using namespace puma::golden;

GoldenSet trace(std::vector<std::vector<double>> rows, std::string status = "completed",
                double end = 2.5) {
  GoldenSet s;
  s.name = "toy";
  s.signals = {"t_s", "a", "b"};
  s.rows = std::move(rows);
  s.status = std::move(status);
  s.end_time_s = end;
  return s;
}

// Rows every 0.5 s from 0 to 2.5 s: a = t, b = 100 sin t.
GoldenSet reference() {
  std::vector<std::vector<double>> rows;
  for (int k = 0; k <= 5; ++k) {
    const double t = 0.5 * k;
    rows.push_back({t, t, 100 * std::sin(t)});
  }
  return trace(rows);
}

TEST(GoldenSet, CsvRoundTripIsBitExact) {
  GoldenSet s = reference();
  s.rows[1][1] = 0.1 + 0.2;  // not a short decimal
  s.rows[2][2] = -1.0 / 3.0;
  s.provenance = {{"commit", "abc"}, {"reason", "test: a, b"}};
  const GoldenSet r = parse_csv(to_csv(s), "toy", "toy.csv");
  EXPECT_EQ(r.signals, s.signals);
  ASSERT_EQ(r.rows.size(), s.rows.size());
  for (std::size_t i = 0; i < s.rows.size(); ++i)
    for (std::size_t j = 0; j < s.rows[i].size(); ++j) EXPECT_EQ(r.rows[i][j], s.rows[i][j]);
  EXPECT_EQ(r.status, "completed");
  EXPECT_EQ(r.end_time_s, 2.5);
  EXPECT_EQ(r.provenance, s.provenance);
}

TEST(GoldenSet, MalformedFilesAreRejectedNamingTheLine) {
  const std::string good = to_csv(reference());
  auto expect_error = [](const std::string& text, const std::string& needle) {
    try {
      parse_csv(text, "toy", "toy.csv");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  EXPECT_NO_FATAL_FAILURE(expect_error("# end_time_s: 1\n", "no header line"));
  EXPECT_NO_FATAL_FAILURE(expect_error("# end_time_s: 1\nt_s,a\n", "no data rows"));
  EXPECT_NO_FATAL_FAILURE(expect_error("# end_time_s: 1\nt_s,a\n0,1,2\n", "toy.csv:3: 3 fields"));
  EXPECT_NO_FATAL_FAILURE(
      expect_error("# end_time_s: 1\nt_s,a\n0,nan\n", "'nan' is not a finite number"));
  EXPECT_NO_FATAL_FAILURE(expect_error("# end_time_s: 1\nt_s,a\n0,1x\n", "'1x'"));
  EXPECT_NO_FATAL_FAILURE(expect_error("t_s,a\n0,1\n", "no '# end_time_s:' line"));
  EXPECT_NO_FATAL_FAILURE(expect_error("#bad\n" + good, "expected '# key: value'"));
}

// Issue 18: a second "# status:" line won silently, and of two columns with one name the
// first was compared; the bytes after a NUL were read as more data.
TEST(GoldenSet, ARepeatedHeaderLineOrColumnOrANulByteIsRejected) {
  auto error_of = [](const std::string& text) -> std::string {
    return puma::testing::error_message<std::invalid_argument>(
        [&] { (void)parse_csv(text, "toy", "toy.csv"); });
  };
  EXPECT_EQ(error_of("# status: completed\n# end_time_s: 1\n# status: diverged\nt_s,a\n0,1\n"),
            "toy.csv:3: '# status:' given twice (first on line 1)");
  EXPECT_EQ(error_of("# end_time_s: 1\n# end_time_s: 2\nt_s,a\n0,1\n"),
            "toy.csv:2: '# end_time_s:' given twice (first on line 1)");
  EXPECT_EQ(error_of("# commit: a\n# end_time_s: 1\n# commit: b\nt_s,a\n0,1\n"),
            "toy.csv:3: '# commit:' given twice (first on line 1)");
  EXPECT_EQ(error_of("# end_time_s: 1\nt_s,a,b,a\n0,1,2,3\n"), "toy.csv:2: column 'a' given twice");
  EXPECT_EQ(error_of(std::string("# end_time_s: 1\nt_s,a\n0,1\n\0002,3\n", 31)),
            "toy.csv: a NUL byte at byte 26 (not a text file)");
}

TEST(GoldenTolerance, IsSafetyTimesTheSpreadPerWindowWithAFloor) {
  const GoldenSet ref = reference();
  GoldenSet v1 = ref, v2 = ref;
  v1.rows[1][1] += 1e-6;  // t = 0.5: window 0
  v2.rows[3][1] -= 3e-6;  // t = 1.5: window 1
  v2.rows[4][2] += 2e-4;  // t = 2.0: window 2, signal b
  ToleranceRule rule;
  rule.window_s = 1.0;
  const SetTolerances t = derive_tolerances(ref, {v1, v2}, rule);
  const SignalTolerance& a = t.signals.at("a");
  ASSERT_EQ(a.tolerance.size(), 3u);
  // (x + d) - x recovers d only to the rounding of x: compare to 1e-9 relative.
  EXPECT_NEAR(a.spread[0], 1e-6, 1e-15);
  EXPECT_NEAR(a.tolerance[0], 1e-5, 1e-14);
  EXPECT_NEAR(a.tolerance[1], 3e-5, 3e-14);
  EXPECT_EQ(a.tolerance[2], 1e-12 * 2.5);  // no spread: the floor, 1e-12 x max|a|
  const SignalTolerance& b = t.signals.at("b");
  EXPECT_EQ(b.tolerance[0], 1e-12 * 100 * std::sin(1.5));
  EXPECT_NEAR(b.tolerance[2], 2e-3, 2e-12);
  EXPECT_TRUE(t.status_agrees);
  EXPECT_EQ(t.end_time_tolerance_s, 1e-9);
}

// The manifest must give exactly the golden CSV's signals, one tolerance a window: a missing
// signal was an internal error at the comparison, an unknown one passed unread, and one
// window's tolerance stood for every window of a longer run.
TEST(GoldenTolerance, AManifestThatDoesNotFitItsGoldenSetIsRejectedNamingTheKey) {
  const GoldenSet ref = reference();
  ToleranceRule rule;
  rule.window_s = 1.0;
  const SetTolerances fit = derive_tolerances(ref, {ref}, rule);
  EXPECT_NO_THROW(check_tolerances_fit(fit, ref, rule, "m.json"));
  const auto message = [&](const SetTolerances& t) -> std::string {
    return puma::testing::error_message<std::invalid_argument>(
        [&] { (void)check_tolerances_fit(t, ref, rule, "m.json"); });
  };
  SetTolerances missing = fit;
  missing.signals.erase("b");
  EXPECT_EQ(message(missing),
            "m.json: key 'sets.toy.signals.b': missing (a column of the golden CSV)");
  SetTolerances unknown = fit;
  unknown.signals["nosuch"] = fit.signals.at("a");
  EXPECT_EQ(
      message(unknown),
      "m.json: key 'sets.toy.signals.nosuch': unknown signal (not a column of the golden CSV)");
  SetTolerances short_of_windows = fit;
  short_of_windows.signals.at("a").tolerance.resize(1);
  EXPECT_NE(
      message(short_of_windows).find("key 'sets.toy.signals.a.tolerance': expected 3 entries"),
      std::string::npos)
      << message(short_of_windows);
}

TEST(GoldenCompare, WithinTolerancePassesAboveFailsNamingSignalAndTime) {
  const GoldenSet ref = reference();
  GoldenSet v = ref;
  v.rows[3][1] += 1e-6;
  const ToleranceRule rule;
  const SetTolerances t = derive_tolerances(ref, {v}, rule);  // a: 1e-5 in window 1
  GoldenSet fresh = ref;
  fresh.rows[2][1] += 0.9e-5;  // t = 1.0, window 1
  EXPECT_TRUE(compare_set(ref, t, rule, fresh).pass);
  fresh.rows[2][1] += 0.2e-5;
  const SetComparison c = compare_set(ref, t, rule, fresh);
  EXPECT_FALSE(c.pass);
  ASSERT_EQ(c.problems.size(), 1u);
  EXPECT_NE(c.problems[0].find("a: |fresh - golden| = 1.1e-05 > tolerance 1e-05 at t = 1"),
            std::string::npos)
      << c.problems[0];
  // The same deviation in a window without spread is far above its floor.
  GoldenSet late = ref;
  late.rows[5][1] += 1e-9;
  EXPECT_FALSE(compare_set(ref, t, rule, late).pass);
}

TEST(GoldenCompare, StatusEndTimeAndRowCountAreCompared) {
  const GoldenSet ref = reference();
  const ToleranceRule rule;
  const SetTolerances t = derive_tolerances(ref, {ref}, rule);
  GoldenSet diverged = ref;
  diverged.status = "diverged";
  EXPECT_FALSE(compare_set(ref, t, rule, diverged).pass);
  GoldenSet later = ref;
  later.end_time_s += 1e-6;
  EXPECT_FALSE(compare_set(ref, t, rule, later).pass);
  GoldenSet shorter = ref;
  shorter.rows.resize(3);
  EXPECT_FALSE(compare_set(ref, t, rule, shorter).pass);
  GoldenSet nan = ref;
  nan.rows[1][2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(compare_set(ref, t, rule, nan).pass);
}

TEST(GoldenManifest, RoundTripsAndRejectsMalformedText) {
  Manifest m;
  m.generated = {{"commit", "abc"}, {"date", "2026-12-12"}, {"reason", "r"}};
  m.variants = {"step halved"};
  m.sets.push_back(derive_tolerances(reference(), {reference()}, m.rule));
  const Manifest r = parse_manifest(manifest_json(m), "manifest.json");
  EXPECT_EQ(r.generated, m.generated);
  EXPECT_EQ(r.variants, m.variants);
  ASSERT_EQ(r.sets.size(), 1u);
  EXPECT_EQ(find_set(r, "toy").signals.at("b").tolerance, m.sets[0].signals.at("b").tolerance);
  EXPECT_THROW(parse_manifest("{}", "m.json"), std::invalid_argument);
  EXPECT_THROW(parse_manifest("{\"format\": \"other\"}", "m.json"), std::invalid_argument);
  EXPECT_THROW(find_set(r, "none"), std::invalid_argument);
}

// Issue 18: the manifest reader kept the last of two equal keys and ignored unknown ones
// (a "tolerances" typo for "tolerance" left the set without its numbers unnoticed).
TEST(GoldenManifest, ADuplicateOrUnknownKeyIsRejectedNamingIt) {
  Manifest m;
  m.generated = {{"commit", "abc"}};
  m.variants = {"step halved"};
  m.sets.push_back(derive_tolerances(reference(), {reference()}, m.rule));
  const std::string good = manifest_json(m);
  auto error_of = [](const std::string& text) -> std::string {
    return puma::testing::error_message<std::invalid_argument>(
        [&] { (void)parse_manifest(text, "manifest.json"); });
  };
  ASSERT_EQ(error_of(good), "");
  auto edited = [&good](const std::string& from, const std::string& to) {
    std::string t = good;
    const auto at = t.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    if (at != std::string::npos) t.replace(at, from.size(), to);
    return t;
  };
  EXPECT_EQ(error_of(edited("\"safety\":", "\"safety\": 1, \"safety\":")),
            "manifest.json: key 'rule.safety': duplicate key");
  EXPECT_EQ(error_of(edited("\"tolerance\":", "\"spread\": [1], \"tolerance\":")),
            "manifest.json: key 'sets.toy.signals.a.spread': duplicate key");
  EXPECT_NE(error_of(edited("\"tolerance\":", "\"tolerances\":"))
                .find("manifest.json: key 'sets.toy.signals.a.tolerances': unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(edited("\"format\":", "\"comment\": \"x\", \"format\":"))
                .find("manifest.json: key 'comment': unknown key"),
            std::string::npos);
  EXPECT_NE(error_of(edited("\"safety\": 10", "\"safety\": 0"))
                .find("manifest.json: key 'rule.safety': expected a positive number"),
            std::string::npos);
  EXPECT_EQ(error_of(edited("\"file\": \"toy.csv\"", "\"file\": \"other.csv\"")),
            "manifest.json: key 'sets.toy.file': expected \"toy.csv\" (the set's CSV file)");
  EXPECT_NE(
      error_of(good + std::string(1, '\0') + "x").find("manifest.json: not valid JSON: a NUL"),
      std::string::npos);
}

}  // namespace

// Checks (2) and (3) of singularity_map: the aspects' IK branch labels and the
// non-cuspidality check.
#include <cmath>
#include <numbers>
#include <set>

#include <gtest/gtest.h>

#include "arrangement.hpp"
#include "aspects.hpp"
#include "grid_regions.hpp"
#include "singular_curves.hpp"

namespace puma::singularity_map {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

struct Fixture {
  KinematicParameters p = kinematic_parameters(default_model());
  JointBox box = joint_box(p);
  Arrangement arrangement = build_arrangement(box, singular_curves(p, box, 1e-7).pieces);
  std::vector<FaceLabel> labels = label_faces(p, arrangement.faces);
};
const Fixture& fixture() {
  static const Fixture f;
  return f;
}

TEST(SingularityMapLabels, IkLabelAgreesWithTheFactorSignsInEveryFace) {
  const Fixture& f = fixture();
  ASSERT_EQ(f.labels.size(), 6u);
  std::set<std::string> distinct;
  for (const FaceLabel& l : f.labels) {
    EXPECT_TRUE(l.ik_found);
    EXPECT_EQ(l.ik, l.from_factors);
    distinct.insert(to_string(l.ik));
  }
  EXPECT_EQ(distinct.size(), 4u);  // six faces, four labels (the corners repeat two)
}

TEST(SingularityMapLabels, NamedPosesLieInTheFacesTheirLabelsPredict) {
  // By hand: at qz (0, 0) the factors are a2 + a3 > 0 and d4 > 0: left, and equal signs
  // make the elbow down (README: "at qz the elbow is down"). At qr (-90, 90) deg they are
  // a3 < 0 and -a3 > 0: right/up. The bottom-left corner (-220, -40) deg is past two
  // shoulder curves from qr's side: left/down again, but a different face from qz's.
  const Fixture& f = fixture();
  const FaceLocator locator(f.arrangement.faces);
  const int at_qz = locator.locate({0, 0});
  const int at_qr = locator.locate({-90 * kDeg, 90 * kDeg});
  const int corner = locator.locate({-220 * kDeg, -40 * kDeg});
  ASSERT_GE(at_qz, 0);
  ASSERT_GE(at_qr, 0);
  ASSERT_GE(corner, 0);
  EXPECT_EQ(to_string(f.labels[at_qz].ik), "left/down");
  EXPECT_EQ(to_string(f.labels[at_qr].ik), "right/up");
  EXPECT_EQ(to_string(f.labels[corner].ik), "left/down");
  EXPECT_NE(corner, at_qz);
  EXPECT_LT(f.arrangement.faces[corner].area_rad2, 0.05 * f.box.area());
}

TEST(SingularityMapLabels, BranchLabelIsConstantInsideEachAspect) {
  const Fixture& f = fixture();
  const LabelConstancy c = check_label_constancy(f.p, f.arrangement.faces, f.labels, 4000, 11, 2);
  EXPECT_EQ(c.ik_failures, 0);
  EXPECT_EQ(c.unlocated, 0);
  for (std::size_t i = 0; i < f.labels.size(); ++i) {
    SCOPED_TRACE("face " + std::to_string(i));
    EXPECT_GE(c.samples[i], 5);  // the smallest face is 0.6 % of the box
    EXPECT_EQ(c.mismatches[i], 0);
  }
}

TEST(SingularityMapLabels, WristFactorSplitsTheTheta5RangeAtZero) {
  const std::vector<WristInterval> w = wrist_intervals(fixture().p);
  ASSERT_EQ(w.size(), 2u);  // theta5 in [-100, 100] deg: s5 = 0 at 0 only (pi is outside)
  EXPECT_NEAR(w[0].theta5_min_rad, -100 * kDeg, 1e-12);
  EXPECT_EQ(w[0].theta5_max_rad, 0.0);
  EXPECT_EQ(w[0].wrist, Wrist::flip);
  EXPECT_EQ(w[1].wrist, Wrist::no_flip);
}

TEST(SingularityMapCuspidality, NoPoseHasTwoSolutionsInOneAspect) {
  const Fixture& f = fixture();
  const CuspidalityCheck c = check_non_cuspidality(f.p, f.arrangement.faces, f.labels, 400, 5, 2);
  EXPECT_EQ(c.poses, 400);
  EXPECT_GT(c.generic, 390);
  EXPECT_EQ(c.violations, 0);
  EXPECT_EQ(c.max_in_one_aspect, 1);
  EXPECT_EQ(c.generating_recovered, c.generic);
  EXPECT_EQ(c.label_mismatches, 0);
  EXPECT_EQ(c.unlocated, 0);
  EXPECT_EQ(c.torus_eight, c.torus_generic);
  EXPECT_EQ(c.torus_violations, 0);
  EXPECT_TRUE(c.non_cuspidal());
  // Some poses have solutions in several aspects inside the limits.
  std::int64_t multi = 0;
  for (int n = 2; n <= 8; ++n) multi += c.in_limit_solutions[n];
  EXPECT_GT(multi, 0);
}

TEST(SingularityMapCuspidality, CheckReportsTwoSolutionsInOneAspectWhenTheAspectsAreMerged) {
  // The same check with the whole box as one "aspect" must find poses with several
  // solutions in it: the check can fail.
  const Fixture& f = fixture();
  ArrangementFace whole;
  whole.outer = {{f.box.theta2_min, f.box.theta3_min},
                 {f.box.theta2_max, f.box.theta3_min},
                 {f.box.theta2_max, f.box.theta3_max},
                 {f.box.theta2_min, f.box.theta3_max}};
  const std::vector<ArrangementFace> one = {whole};
  const std::vector<FaceLabel> label = {f.labels[0]};
  const CuspidalityCheck c = check_non_cuspidality(f.p, one, label, 200, 5, 2);
  EXPECT_GT(c.violations, 0);
  EXPECT_GT(c.max_in_one_aspect, 1);
  EXPECT_FALSE(c.non_cuspidal());
}

}  // namespace
}  // namespace puma::singularity_map

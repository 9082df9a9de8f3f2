#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <set>
#include <stdexcept>

#include <gtest/gtest.h>

#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/kinematics/singularities.hpp"
#include "support/angles.hpp"
#include "support/random_states.hpp"

namespace puma {
namespace {

using testing::max_angle_difference;

const KinematicParameters& params() {
  static const KinematicParameters p = kinematic_parameters(default_model());
  return p;
}

// theta2 in [lo, hi] that puts the wrist centre on the shoulder locus at this theta3: the root
// of 1Px = d4 s23 + a2 c2 + a3 c23, by bisection on its sign change (independent of the IK's
// formulas). A failure when [lo, hi] does not bracket a root.
::testing::AssertionResult shoulder_locus_theta2(const KinematicParameters& p, double q3, double lo,
                                                 double hi, double* q2) {
  auto px = [&](double x) {
    return p.d4_m * std::sin(x + q3) + p.a2_m * std::cos(x) + p.a3_m * std::cos(x + q3);
  };
  if (!(px(lo) * px(hi) < 0.0))
    return ::testing::AssertionFailure() << "no sign change of 1Px on [" << lo << ", " << hi << "]";
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    (px(lo) * px(mid) <= 0 ? hi : lo) = mid;
  }
  *q2 = 0.5 * (lo + hi);
  return ::testing::AssertionSuccess();
}

bool contains(const IkResult& r, const JointVector& q, double tol) {
  for (int i = 0; i < r.count; ++i)
    if (max_angle_difference(r.solutions[i].q_rad, q) < tol) return true;
  return false;
}

// Options that keep only the solutions inside the joint limits.
IkOptions limited_to_the_joint_ranges() {
  IkOptions opt;
  opt.apply_joint_limits = true;
  return opt;
}

bool inside_the_joint_ranges(const KinematicParameters& p, const JointVector& q) {
  return (q.array() >= p.lower_limit_rad.array()).all() &&
         (q.array() <= p.upper_limit_rad.array()).all();
}

TEST(InverseKinematics, EverySolutionReproducesThePose) {
  for (double l6 : {0.0, 0.1}) {
    const auto p = kinematic_parameters(default_model(), l6);
    for (const auto& q : testing::random_configurations(default_model(), 5000, 21)) {
      const Pose X = forward_kinematics(p, q);
      const IkResult r = inverse_kinematics(p, X);
      ASSERT_GT(r.count, 0);
      for (int i = 0; i < r.count; ++i) {
        const IkSolution& s = r.solutions[i];
        // The stored residual is what an independent FK evaluation (the DH product) says.
        const Pose Xs = forward_kinematics_dh(p, s.q_rad);
        ASSERT_LT((Xs.matrix() - X.matrix()).cwiseAbs().maxCoeff(), 1e-9) << q.transpose();
        ASSERT_LT(s.residual(), 1e-9);
      }
    }
  }
}

TEST(InverseKinematics, GeneratingConfigurationIsAmongTheSolutions) {
  for (double l6 : {0.0, 0.1}) {
    const auto p = kinematic_parameters(default_model(), l6);
    for (const auto& q : testing::random_configurations(default_model(), 5000, 22)) {
      const IkResult r = inverse_kinematics(p, forward_kinematics(p, q));
      ASSERT_TRUE(contains(r, q, 1e-7)) << "q = " << q.transpose();
    }
  }
}

TEST(InverseKinematics, GeneralPoseHasEightDistinctLabelledSolutions) {
  for (const auto& q : testing::random_configurations(default_model(), 500, 23)) {
    const IkResult r = inverse_kinematics(params(), forward_kinematics(params(), q));
    ASSERT_EQ(r.status, IkStatus::regular);
    ASSERT_EQ(r.count, 8);
    std::set<std::string> labels;
    for (int i = 0; i < r.count; ++i) {
      labels.insert(to_string(r.solutions[i].branch));
      for (int j = 0; j < i; ++j)
        EXPECT_GT(max_angle_difference(r.solutions[i].q_rad, r.solutions[j].q_rad), 1e-6);
    }
    EXPECT_EQ(labels.size(), 8u);
  }
}

// The labels follow from the geometry of each solution, not from its slot.
TEST(InverseKinematics, BranchLabelsMatchTheGeometryOfEachSolution) {
  const auto& p = params();
  for (const auto& q : testing::random_configurations(default_model(), 500, 24)) {
    const IkResult r = inverse_kinematics(p, forward_kinematics(p, q));
    for (int i = 0; i < r.count; ++i) {
      const IkSolution& s = r.solutions[i];
      const SingularFactors f = singular_factors(p, s.q_rad);
      // Shoulder: the sign of 1Px (the shoulder factor).
      EXPECT_EQ(s.branch.shoulder, f.shoulder_m > 0 ? Shoulder::left : Shoulder::right);
      // Elbow up: the elbow point lies above the shoulder-wrist line, judged in frame 1
      // from the positions themselves.
      const double c2 = std::cos(s.q_rad[1]), s2 = std::sin(s.q_rad[1]);
      const double c23 = std::cos(s.q_rad[1] + s.q_rad[2]), s23 = std::sin(s.q_rad[1] + s.q_rad[2]);
      const Eigen::Vector2d elbow(p.a2_m * c2, -p.a2_m * s2);  // (x1, z1)
      const Eigen::Vector2d wrist(elbow.x() + c23 * p.a3_m + s23 * p.d4_m,
                                  elbow.y() - s23 * p.a3_m + c23 * p.d4_m);
      const double height_above_line =
          (wrist.x() * elbow.y() - wrist.y() * elbow.x()) * (wrist.x() > 0 ? 1 : -1);
      EXPECT_EQ(s.branch.elbow, height_above_line > 0 ? Elbow::up : Elbow::down);
      EXPECT_EQ(s.branch.wrist, std::sin(s.q_rad[4]) >= 0 ? Wrist::no_flip : Wrist::flip);
    }
  }
}

TEST(InverseKinematics, ShoulderBranchesAreMirrorSolutions) {
  // Changing the shoulder branch moves theta1 by pi - 2 atan2(d2 + d3, root) (1.31): check
  // the two theta1 values against the closed form.
  const auto& p = params();
  const JointVector q = (JointVector() << 0.3, -0.7, 1.2, 0.4, 0.9, -0.3).finished();
  const IkResult r = inverse_kinematics(p, forward_kinematics(p, q));
  const Eigen::Vector3d w = wrist_centre(p, q);
  const double d = p.shoulder_offset_m();
  const double root = std::sqrt(w.x() * w.x() + w.y() * w.y() - d * d);
  for (int i = 0; i < r.count; ++i) {
    const double expected =
        std::atan2(w.y(), w.x()) -
        std::atan2(d, r.solutions[i].branch.shoulder == Shoulder::left ? root : -root);
    EXPECT_NEAR(std::remainder(r.solutions[i].q_rad[0] - expected, 2 * std::numbers::pi), 0, 1e-12);
  }
}

// Index of the solution equal to q (mod 2 pi), or -1.
int index_of(const IkResult& r, const JointVector& q, double tol) {
  for (int i = 0; i < r.count; ++i)
    if (max_angle_difference(r.solutions[i].q_rad, q) < tol) return i;
  return -1;
}

TEST(InverseKinematics, QzIsWristSingularOnItsOwnBranchOnly) {
  // At qz, theta5 = 0 on the generating branch (left/down); the other three arm branches
  // reach the same pose with sin(theta5) != 0 and keep their flip partners: 1 + 3 x 2 = 7.
  const auto& p = params();
  const IkResult r = inverse_kinematics(p, forward_kinematics(p, qz()));
  EXPECT_EQ(r.status, IkStatus::singular);
  EXPECT_EQ(r.singularities, kSingularWrist);
  EXPECT_EQ(r.count, 7);
  EXPECT_TRUE(r.infinitely_many());
  const int i = index_of(r, qz(), 1e-9);
  ASSERT_GE(i, 0);
  EXPECT_EQ(r.solutions[i].flags, kIkWristSingular | kIkOneParameterFamily);
  EXPECT_EQ(to_string(r.solutions[i].branch), "left/down/no_flip");
  int singular = 0;
  for (int j = 0; j < r.count; ++j) {
    EXPECT_LT(r.solutions[j].residual(), 1e-12);
    singular += (r.solutions[j].flags & kIkWristSingular) != 0;
  }
  EXPECT_EQ(singular, 1);
}

TEST(InverseKinematics, WristSingularityTakesTheta4FromTheSeed) {
  const auto& p = params();
  const JointVector q = (JointVector() << 0.2, -0.5, 1.0, 0.0, 0.0, 0.4).finished();
  IkOptions opt;
  opt.seed_rad = (JointVector() << 0.2, -0.5, 1.0, 0.8, 0.0, -0.4).finished();
  const IkResult r = inverse_kinematics(p, forward_kinematics(p, q), opt);
  ASSERT_EQ(r.singularities, kSingularWrist);
  // The seed's own branch comes first (nearest) and is the singular one.
  const IkSolution& s = r.solutions[0];
  ASSERT_TRUE(s.flags & kIkWristSingular);
  EXPECT_NEAR(s.q_rad[3], 0.8, 1e-12);
  EXPECT_LT(s.residual(), 1e-12);
  // theta4 + theta6 is what the pose fixes (theta5 = 0): 0.4 = 0.8 + theta6.
  EXPECT_NEAR(s.q_rad[5], -0.4, 1e-9);
}

TEST(InverseKinematics, NearlyZeroSin5IsReportedAsWristSingularAndStillExact) {
  const auto& p = params();
  for (double s5 : {1e-12, -1e-12}) {
    const JointVector q = (JointVector() << 0.1, -0.3, 0.9, 0.5, s5, 0.2).finished();
    const IkResult r = inverse_kinematics(p, forward_kinematics(p, q));
    EXPECT_EQ(r.singularities & kSingularWrist, kSingularWrist);
    for (int i = 0; i < r.count; ++i) EXPECT_LT(r.solutions[i].residual(), 1e-11);
  }
}

TEST(InverseKinematics, ShoulderSingularPoseOnTheCylinderIsReported) {
  // Wrist centre exactly on the cylinder rho = |d2 + d3|: (0, d2 + d3, 0.6), theta1 = 0.
  const auto& p = params();
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(0, p.shoulder_offset_m(), 0.6);
  const IkResult r = inverse_kinematics(p, X);
  EXPECT_EQ(r.status, IkStatus::singular);
  EXPECT_TRUE(r.singularities & kSingularShoulder);
  EXPECT_EQ(r.count, 4);
  for (int i = 0; i < r.count; ++i) {
    EXPECT_TRUE(r.solutions[i].flags & kIkShoulderSingular);
    EXPECT_LT(r.solutions[i].residual(), 1e-12);
    EXPECT_NEAR(singular_factors(p, r.solutions[i].q_rad).shoulder_m, 0, 1e-12);
  }
}

TEST(InverseKinematics, ElbowSingularPoseIsReported) {
  // d4 c3 - a3 s3 = 0 at theta3 = atan2(d4, a3).
  const auto& p = params();
  const JointVector q =
      (JointVector() << 0.3, -0.4, std::atan2(p.d4_m, p.a3_m), 0.5, 0.6, 0.7).finished();
  const IkResult r = inverse_kinematics(p, forward_kinematics(p, q));
  EXPECT_EQ(r.status, IkStatus::singular);
  EXPECT_TRUE(r.singularities & kSingularElbow);
  EXPECT_EQ(r.count, 4);
  EXPECT_TRUE(contains(r, q, 1e-6));
  for (int i = 0; i < r.count; ++i) EXPECT_LT(r.solutions[i].residual(), 1e-9);
}

TEST(InverseKinematics, PoseBeyondReachIsUnreachableAtTheElbow) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(1.5, 0.3, 0.2);
  const IkResult r = inverse_kinematics(params(), X);
  EXPECT_EQ(r.status, IkStatus::unreachable_elbow);
  EXPECT_EQ(r.count, 0);
}

TEST(InverseKinematics, WristInsideTheShoulderCylinderIsUnreachableAtTheShoulder) {
  Pose X = Pose::Identity();
  X.translation() = Eigen::Vector3d(0.05, 0.05, 0.5);  // rho = 0.07 < d2 + d3 = 0.1501
  const IkResult r = inverse_kinematics(params(), X);
  EXPECT_EQ(r.status, IkStatus::unreachable_shoulder);
  EXPECT_EQ(r.count, 0);
}

TEST(InverseKinematics, ToolLengthIsRemovedBeforeSolving) {
  // The same flange pose seen through a 0.2 m tool: IK with l6 = 0.2 of X_0E equals IK
  // with l6 = 0 of X_06.
  const auto p0 = kinematic_parameters(default_model(), 0.0);
  const auto pt = kinematic_parameters(default_model(), 0.2);
  const JointVector q = (JointVector() << -0.4, -1.0, 0.6, 1.3, -0.8, 2.0).finished();
  const IkResult a = inverse_kinematics(pt, forward_kinematics(pt, q));
  const IkResult b = inverse_kinematics(p0, forward_kinematics(p0, q));
  ASSERT_EQ(a.count, b.count);
  for (int i = 0; i < a.count; ++i)
    EXPECT_LT(max_angle_difference(a.solutions[i].q_rad, b.solutions[i].q_rad), 1e-9);
}

TEST(InverseKinematics, RejectsNonFinitePoses) {
  Pose X = forward_kinematics(params(), qr());
  X.translation().x() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(inverse_kinematics(params(), X), std::invalid_argument);
  X = forward_kinematics(params(), qr());
  X.linear()(1, 1) = std::numeric_limits<double>::infinity();
  EXPECT_THROW(inverse_kinematics(params(), X), std::invalid_argument);
}

TEST(InverseKinematics, RejectsNonOrthonormalRotations) {
  Pose X = forward_kinematics(params(), qr());
  X.linear() *= 1.001;  // scaled
  EXPECT_THROW(inverse_kinematics(params(), X), std::invalid_argument);
  X = forward_kinematics(params(), qr());
  X.linear().col(0) = -X.linear().col(0);  // a reflection: orthonormal, det -1
  EXPECT_THROW(inverse_kinematics(params(), X), std::invalid_argument);
  try {
    X = forward_kinematics(params(), qr());
    X.linear()(0, 1) += 1e-6;
    inverse_kinematics(params(), X);
    FAIL() << "expected an exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("orthonormal"), std::string::npos) << e.what();
    // The numbers themselves, not "0.000000 exceeds the tolerance 0.000000".
    EXPECT_NE(std::string(e.what()).find("e-06 exceeds the tolerance 1e-09"), std::string::npos)
        << e.what();
    EXPECT_EQ(std::string(e.what()).find("0.000000"), std::string::npos) << e.what();
  }
}

TEST(InverseKinematics, RejectsNonFiniteSeed) {
  IkOptions opt;
  opt.seed_rad = JointVector::Constant(std::numeric_limits<double>::quiet_NaN());
  EXPECT_THROW(inverse_kinematics(params(), forward_kinematics(params(), qr()), opt),
               std::invalid_argument);
}

TEST(InverseKinematics, RejectsASeedBeyondTheBoundNamingTheJoint) {
  // At a wrist-singular pose theta4 comes from the seed: 1e16 rad once made the angle wrap
  // loop for ever, and 1e10 returned angles whose pose was off by up to a radian.
  for (double huge : {1e16, 1e10, 1000.5, -2e3}) {
    IkOptions opt;
    opt.seed_rad = JointVector::Zero();
    (*opt.seed_rad)[3] = huge;
    try {
      (void)inverse_kinematics(params(), forward_kinematics(params(), qz()), opt);
      ADD_FAILURE() << "a seed of " << huge << " rad was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("seed joint 4"), std::string::npos) << e.what();
    }
  }
  IkOptions ok;
  ok.seed_rad = JointVector::Constant(kMaxSeedAngleRad);
  EXPECT_NO_THROW((void)inverse_kinematics(params(), forward_kinematics(params(), qz()), ok));
}

// Every residual reported is that of the angles returned, evaluated again by the DH product,
// for seeds up to the bound, at wrist-singular and regular poses, with and without limits.
TEST(InverseKinematics, EveryReportedResidualIsThatOfTheReturnedAngles) {
  const auto& p = params();
  std::vector<JointVector> poses = testing::random_configurations(default_model(), 200, 77);
  for (int i = 0; i < 40; ++i) poses[i][4] = 0;  // wrist singular
  const auto seeds = testing::random_configurations(default_model(), 200, 78);
  int aliased = 0;
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Pose X = forward_kinematics(p, poses[k]);
    for (bool limits : {false, true}) {
      IkOptions opt;
      opt.apply_joint_limits = limits;
      opt.seed_rad = seeds[k] * (kMaxSeedAngleRad / 4.0);  // |angle| up to about 1000 rad
      opt.seed_rad = opt.seed_rad->cwiseMax(-kMaxSeedAngleRad).cwiseMin(kMaxSeedAngleRad);
      const IkResult r = inverse_kinematics(p, X, opt);
      for (int i = 0; i < r.count; ++i) {
        const IkSolution& s = r.solutions[i];
        aliased += (s.flags & kIkAliased) != 0;
        const Pose Xs = forward_kinematics_dh(p, s.q_rad);
        const double position_m = (Xs.translation() - X.translation()).norm();
        // The reported residual is the honest one, and the honest one is small.
        ASSERT_NEAR(s.position_error_m, position_m, 1e-13) << "pose " << k;
        ASSERT_LT(position_m, 1e-9) << "pose " << k << " seed " << opt.seed_rad->transpose();
        ASSERT_LT(s.rotation_error_rad, 1e-9);
      }
    }
  }
  EXPECT_GT(aliased, 100);  // the seeds did move the angles far from (-pi, pi]
}

TEST(InverseKinematics, JointLimitFilterKeepsOnlySolutionsInsideTheLimits) {
  const auto& p = params();
  const IkOptions opt = limited_to_the_joint_ranges();
  int total_rejected = 0;
  for (const auto& q : testing::random_configurations(default_model(), 1000, 25)) {
    const IkResult r = inverse_kinematics(p, forward_kinematics(p, q), opt);
    const IkResult all = inverse_kinematics(p, forward_kinematics(p, q));
    EXPECT_EQ(r.count + r.rejected_by_limits, all.count);
    total_rejected += r.rejected_by_limits;
    for (int i = 0; i < r.count; ++i) {
      const JointVector& s = r.solutions[i].q_rad;
      EXPECT_TRUE(inside_the_joint_ranges(p, s)) << s.transpose();
      EXPECT_TRUE(r.solutions[i].flags & kIkWithinLimits);
    }
    // q is inside the limits, so it is found; without a seed joints 4 and 6 (range over
    // 360 deg) take the alias in (-pi, pi], so compare modulo 2 pi...
    EXPECT_TRUE(contains(r, q, 1e-7)) << q.transpose();
    // ...and with q as the seed it comes back exactly, first.
    IkOptions seeded = opt;
    seeded.seed_rad = q;
    const IkResult rs = inverse_kinematics(p, forward_kinematics(p, q), seeded);
    ASSERT_GT(rs.count, 0);
    EXPECT_LT((rs.solutions[0].q_rad - q).cwiseAbs().maxCoeff(), 1e-7) << q.transpose();
  }
  EXPECT_GT(total_rejected, 0);  // the filter did something
}

TEST(InverseKinematics, AConfigurationExactlyOnAJointLimitIsKept) {
  // Found by analysis/ik_verify: theta1 exactly at -160 deg came back one ulp below the
  // limit and the solution (with its wrist-flip partner) was rejected.
  const auto& p = params();
  const IkOptions opt = limited_to_the_joint_ranges();
  for (int j = 0; j < 6; ++j) {
    for (const bool upper : {false, true}) {
      JointVector q;
      q << -0.4, -0.16367936889702817, 0.6, -1.0936961617246987, 0.40830542866422559,
          0.052251380962886174;
      q[j] = upper ? p.upper_limit_rad[j] : p.lower_limit_rad[j];
      IkOptions seeded = opt;  // the seed picks the 2 pi alias of joints 4 and 6 (> 360 deg ranges)
      seeded.seed_rad = q;
      const IkResult r = inverse_kinematics(p, forward_kinematics(p, q), seeded);
      bool found = false;
      for (int i = 0; i < r.count; ++i) {
        const JointVector& s = r.solutions[i].q_rad;
        EXPECT_TRUE(inside_the_joint_ranges(p, s)) << s.transpose();
        found = found || (s - q).cwiseAbs().maxCoeff() < 1e-9;
      }
      EXPECT_TRUE(found) << "joint " << j + 1 << (upper ? " upper" : " lower") << ": "
                         << q.transpose();
    }
  }
}

TEST(InverseKinematics, PoseOnlyReachableOutsideTheLimitsSaysSo) {
  // |theta5| > 100 deg in every solution happens for some poses; find one and check.
  const auto& p = params();
  const IkOptions opt = limited_to_the_joint_ranges();
  int found = 0;
  for (const auto& q0 : testing::random_configurations(default_model(), 400, 26)) {
    JointVector q = q0;
    q[4] = 2.9;  // outside the +-100 deg limit
    const IkResult r = inverse_kinematics(p, forward_kinematics(p, q), opt);
    if (r.count == 0) {
      EXPECT_EQ(r.status, IkStatus::outside_joint_limits);
      EXPECT_GT(r.rejected_by_limits, 0);
      ++found;
    }
  }
  EXPECT_GT(found, 0);
}

TEST(InverseKinematics, SolutionsAreOrderedByDistanceToTheSeed) {
  const auto& p = params();
  for (SeedDistance metric : {SeedDistance::l2, SeedDistance::linf}) {
    for (const auto& q : testing::random_configurations(default_model(), 200, 27)) {
      IkOptions opt;
      opt.seed_distance = metric;
      opt.seed_rad = q + JointVector::Constant(1e-3);
      const IkResult r = inverse_kinematics(p, forward_kinematics(p, q), opt);
      ASSERT_GT(r.count, 0);
      EXPECT_LT((r.solutions[0].q_rad - q).cwiseAbs().maxCoeff(), 1e-7);
      auto dist = [&](const JointVector& s) {
        const JointVector d = s - *opt.seed_rad;
        return metric == SeedDistance::l2 ? d.norm() : d.cwiseAbs().maxCoeff();
      };
      for (int i = 1; i < r.count; ++i)
        EXPECT_LE(dist(r.solutions[i - 1].q_rad), dist(r.solutions[i].q_rad));
    }
  }
}

TEST(InverseKinematics, SeedSelectsTheTwoPiAliasNearIt) {
  const auto& p = params();
  const JointVector q = (JointVector() << 0.3, -0.7, 1.2, 0.4, 0.9, -0.3).finished();
  IkOptions opt;
  opt.seed_rad = q;
  (*opt.seed_rad)[5] += 2 * std::numbers::pi;
  const IkResult r = inverse_kinematics(p, forward_kinematics(p, q), opt);
  EXPECT_NEAR(r.solutions[0].q_rad[5], q[5] + 2 * std::numbers::pi, 1e-9);
  EXPECT_TRUE(r.solutions[0].flags & kIkAliased);
}

TEST(InverseKinematics, StatusAndFlagNamesAreStable) {
  EXPECT_EQ(to_string(IkStatus::unreachable_shoulder), "unreachable_shoulder");
  EXPECT_EQ(to_string(IkStatus::unreachable_elbow), "unreachable_elbow");
  EXPECT_EQ(singularities_to_string(kSingularShoulder | kSingularWrist), "shoulder+wrist");
  EXPECT_EQ(to_string(IkBranch{Shoulder::right, Elbow::up, Wrist::flip}), "right/up/flip");
  EXPECT_STREQ(ik_flag_names()[2], "wrist_singular");
}

// --- Numerical edge cases (issue 9): exactly on, just inside and just outside the singular
// loci (s5 = +-1e-12, the shoulder cylinder, the elbow reach boundary, the three at once).
// Oracle: forward kinematics by the DH product, independent of the closed forms the IK inverts.

constexpr double kPi = std::numbers::pi;

KinematicParameters params(double l6) { return kinematic_parameters(default_model(), l6); }

// Every number of every solution is finite, and every solution reproduces the pose by the
// DH product (not the closed form the solver inverts) within `tol`.
void expect_finite_solutions_reproducing(const KinematicParameters& p, const Pose& X,
                                         const IkResult& r, double tol) {
  for (int i = 0; i < r.count; ++i) {
    const IkSolution& s = r.solutions[i];
    ASSERT_TRUE(s.q_rad.allFinite()) << "solution " << i;
    ASSERT_TRUE(std::isfinite(s.position_error_m) && std::isfinite(s.rotation_error_rad));
    const Pose Xs = forward_kinematics_dh(p, s.q_rad);
    EXPECT_LT((Xs.matrix() - X.matrix()).cwiseAbs().maxCoeff(), tol)
        << "solution " << i << " (" << to_string(s.branch) << ") q = " << s.q_rad.transpose();
    EXPECT_LT(s.residual(), tol);
  }
}

TEST(IkEdgeCases, Sin5OfPlusMinusOneEMinus12IsWristSingularFiniteAndExact) {
  for (double l6 : {0.0, 0.1}) {
    const auto p = params(l6);
    for (double s5 : {1e-12, -1e-12, 0.0, -0.0}) {
      const JointVector q = (JointVector() << 0.4, -0.7, 1.1, -0.6, s5, 0.9).finished();
      const Pose X = forward_kinematics(p, q);
      const IkResult r = inverse_kinematics(p, X);
      EXPECT_EQ(r.status, IkStatus::singular) << "s5 = " << s5;
      EXPECT_TRUE(r.singularities & kSingularWrist);
      EXPECT_TRUE(r.infinitely_many());
      // The generating arm branch is one one-parameter family (one representative, the
      // flip partner is the same family); the three other arm branches are regular wrists
      // with their flip partners: 1 + 3 x 2 = 7.
      ASSERT_EQ(r.count, 7) << "s5 = " << s5;
      EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-11));
      int wrist_flagged = 0;
      for (int i = 0; i < r.count; ++i) {
        if (!(r.solutions[i].flags & kIkWristSingular)) continue;
        ++wrist_flagged;
        EXPECT_TRUE(r.solutions[i].flags & kIkOneParameterFamily);
      }
      EXPECT_EQ(wrist_flagged, 1);
      // Seeded with the generating configuration, the first solution is it (theta4 from the
      // seed on the continuum theta4 + theta6 = const).
      IkOptions o;
      o.seed_rad = q;
      const IkResult rs = inverse_kinematics(p, X, o);
      ASSERT_GT(rs.count, 0);
      EXPECT_LT(testing::max_angle_difference(rs.solutions[0].q_rad, q), 1e-9);
    }
  }
}

TEST(IkEdgeCases, Sin5JustOutsideTheSingularToleranceIsRegularAndExact) {
  // |s5| = 1e-9 > singular_sin5_tolerance = 1e-10: the regular formulas (1.46)-(1.58) with a
  // tiny divisor. theta4 and theta6 are then ill-conditioned but their combination is not:
  // the pose must still be reproduced.
  const auto p = params(0.1);
  for (double s5 : {1e-9, -1e-9}) {
    const JointVector q = (JointVector() << -0.3, -1.2, 0.4, 0.7, s5, -0.5).finished();
    const Pose X = forward_kinematics(p, q);
    const IkResult r = inverse_kinematics(p, X);
    EXPECT_EQ(r.singularities & kSingularWrist, 0u) << "s5 = " << s5;
    ASSERT_EQ(r.count, 8);
    EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-9));
  }
}

// A pose whose wrist centre is at horizontal distance rho from z0, azimuth phi, height z
// (l6 = 0: the wrist centre is the tool point).
Pose pose_with_wrist_at(double rho, double phi, double z) {
  Pose X = Pose::Identity();
  X.linear() = Eigen::AngleAxisd(1.1, Eigen::Vector3d(-1, 2, 0.5).normalized()).toRotationMatrix();
  X.translation() = Eigen::Vector3d(rho * std::cos(phi), rho * std::sin(phi), z);
  return X;
}

TEST(IkEdgeCases, ExactlyOnTheShoulderCylinderAtAnyAzimuthIsSingularAndExact) {
  const auto p = params();
  const double r0 = std::abs(p.shoulder_offset_m());
  for (double phi : {0.0, 0.3, 1.9, -2.6, kPi}) {
    const Pose X = pose_with_wrist_at(r0, phi, 0.45);
    const IkResult r = inverse_kinematics(p, X);
    EXPECT_EQ(r.status, IkStatus::singular) << "phi = " << phi;
    EXPECT_TRUE(r.singularities & kSingularShoulder);
    ASSERT_EQ(r.count, 4) << "the two shoulder branches merge";
    EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-9));
    for (int i = 0; i < r.count; ++i)
      EXPECT_NEAR(singular_factors(p, r.solutions[i].q_rad).shoulder_m, 0, 1e-9);
  }
}

TEST(IkEdgeCases, ShoulderCylinderToleranceSeparatesSingularFromUnreachable) {
  const auto p = params();
  const double r0 = std::abs(p.shoulder_offset_m());
  // 1e-11 m inside (within singular_length_tolerance_m = 1e-10): merged, residual bounded by
  // about the distance to the cylinder.
  const Pose inside_a_little = pose_with_wrist_at(r0 - 1e-11, 0.8, 0.3);
  const IkResult a = inverse_kinematics(p, inside_a_little);
  EXPECT_EQ(a.status, IkStatus::singular);
  EXPECT_TRUE(a.singularities & kSingularShoulder);
  EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, inside_a_little, a, 1e-9));
  // 1e-8 m inside: no real root of (1.31), no solution, no NaN anywhere.
  const IkResult b = inverse_kinematics(p, pose_with_wrist_at(r0 - 1e-8, 0.8, 0.3));
  EXPECT_EQ(b.status, IkStatus::unreachable_shoulder);
  EXPECT_EQ(b.count, 0);
  // 1e-8 m outside: two distinct, regular shoulder branches.
  const Pose outside = pose_with_wrist_at(r0 + 1e-8, 0.8, 0.3);
  const IkResult c = inverse_kinematics(p, outside);
  EXPECT_EQ(c.singularities & kSingularShoulder, 0u);
  EXPECT_EQ(c.count, 8);
  EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, outside, c, 1e-9));
}

TEST(IkEdgeCases, ConfigurationOnTheShoulderLocusIsRecovered) {
  // 1Px = d4 s23 + a2 c2 + a3 c23 = 0 solved for theta2 at a given theta3 (bisection on the
  // sign change, independent of the IK's formulas): the wrist centre is on the cylinder.
  const auto p = params(0.1);
  const double q3 = 0.6;
  double q2 = 0;
  ASSERT_TRUE(shoulder_locus_theta2(p, q3, -2.0, 0.5, &q2));
  const JointVector q = (JointVector() << 0.7, q2, q3, 0.3, 0.9, -0.4).finished();
  ASSERT_NEAR(singular_factors(p, q).shoulder_m, 0, 1e-15);
  const Pose X = forward_kinematics(p, q);
  const IkResult r = inverse_kinematics(p, X);
  EXPECT_EQ(r.status, IkStatus::singular);
  EXPECT_TRUE(r.singularities & kSingularShoulder);
  EXPECT_TRUE(contains(r, q, 1e-6));
  EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-9));
}

TEST(IkEdgeCases, ElbowReachBoundaryToleranceSeparatesSingularFromUnreachable) {
  // The wrist centre at distance |k| from the shoulder, pushed along the reach direction of
  // the stretched arm (theta3 = atan2(d4, a3) is the elbow locus, the arm's maximal reach).
  const auto p = params();
  const JointVector q =
      (JointVector() << 0.2, -0.9, std::atan2(p.d4_m, p.a3_m), 0.4, 0.8, 0.1).finished();
  ASSERT_NEAR(singular_factors(p, q).elbow_m, 0, 1e-15);
  const Pose X = forward_kinematics(p, q);
  // The shoulder point (origin of frame 2 offset by d2 + d3 along y1 is where the wrist
  // circle is centred); moving the wrist away from frame 2's origin along the line to it
  // leaves the reach sphere.
  const LinkFrames f = link_frames(p, q);
  const Eigen::Vector3d shoulder = f.X_0i[1].translation() + p.d3_m * f.X_0i[1].linear().col(2);
  const Eigen::Vector3d out = (X.translation() - shoulder).normalized();
  for (double d : {0.0, 1e-11, -1e-11}) {
    Pose Xd = X;
    Xd.translation() += d * out;
    const IkResult r = inverse_kinematics(p, Xd);
    EXPECT_EQ(r.status, IkStatus::singular) << "d = " << d;
    EXPECT_TRUE(r.singularities & kSingularElbow) << "d = " << d;
    EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, Xd, r, 1e-9));
  }
  Pose beyond = X;
  beyond.translation() += 1e-8 * out;
  const IkResult r = inverse_kinematics(p, beyond);
  EXPECT_EQ(r.status, IkStatus::unreachable_elbow);
  EXPECT_EQ(r.count, 0);
}

TEST(IkEdgeCases, ElbowJointExactlyOnItsLimitsIsKeptByTheLimitFilter) {
  const auto p = params(0.1);
  IkOptions o;
  o.apply_joint_limits = true;
  for (double q3 : {p.lower_limit_rad[2], p.upper_limit_rad[2]}) {
    const JointVector q = (JointVector() << 0.3, -0.8, q3, 0.2, 0.7, 0.5).finished();
    const Pose X = forward_kinematics(p, q);
    const IkResult r = inverse_kinematics(p, X, o);
    ASSERT_GT(r.count, 0) << "q3 = " << q3;
    EXPECT_TRUE(contains(r, q, 1e-7)) << "q3 = " << q3;
    for (int i = 0; i < r.count; ++i) {
      EXPECT_TRUE(r.solutions[i].flags & kIkWithinLimits);
      EXPECT_GE(r.solutions[i].q_rad[2], p.lower_limit_rad[2]);
      EXPECT_LE(r.solutions[i].q_rad[2], p.upper_limit_rad[2]);
    }
    EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-9));
  }
}

TEST(IkEdgeCases, AllThreeSingularitiesAtOnceStayFiniteAndExact) {
  // Elbow stretched, theta2 from the shoulder locus at that theta3 (bisection), s5 = 0.
  const auto p = params();
  const double q3 = std::atan2(p.d4_m, p.a3_m);
  double q2 = 0;
  ASSERT_TRUE(shoulder_locus_theta2(p, q3, -3.0, 0.0, &q2));
  const JointVector q = (JointVector() << -0.5, q2, q3, 0.6, 0.0, 0.2).finished();
  const Pose X = forward_kinematics(p, q);
  const IkResult r = inverse_kinematics(p, X);
  EXPECT_EQ(r.status, IkStatus::singular);
  EXPECT_EQ(r.singularities, kSingularShoulder | kSingularElbow | kSingularWrist)
      << singularities_to_string(r.singularities);
  ASSERT_GT(r.count, 0);
  EXPECT_NO_FATAL_FAILURE(expect_finite_solutions_reproducing(p, X, r, 1e-9));
  EXPECT_NEAR(jacobian_determinant(p, q), 0, 1e-12);
}

}  // namespace
}  // namespace puma

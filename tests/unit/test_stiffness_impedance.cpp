// Active stiffness (2.8)-(2.13), impedance without force measurement (Fig. 2.8, (2.14)-(2.15)),
// impedance with force measurement through 1/Z(s) (Fig. 2.9, (2.16)) and the external
// hybrid loop (Fig. 2.15), each checked by its defining property on a static push of the
// planar PUMA on an inclined plane (lib/puma560/experiment/static_push): the Cartesian stiffness
// measured as force / displacement, the Z(s) step response, the steady force F^d.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "puma560/control/active_stiffness_controller.hpp"
#include "puma560/control/external_hybrid_controller.hpp"
#include "puma560/control/impedance_controller.hpp"
#include "puma560/experiment/static_push.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/model/model.hpp"
#include "puma560/sim/simulate.hpp"

namespace puma {
namespace {

DynamicModel robot() {
  DynamicModel dm = dynamic_model(default_model());
  dm.kinematics = kinematic_parameters(default_model(), 0.1);
  dm.options.include_friction = false;  // static equilibria without stiction-like creep
  return dm;
}

JointVector pose() {
  JointVector q = JointVector::Zero();
  q[1] = -0.5;
  q[2] = 0.7;  // well away from the elbow singularity at q3 = pi/2 (J_c would be near singular)
  q[4] = 0.5;
  return q;
}
constexpr double kB0 = 0.3;  // plane inclination [rad]

SimulationOptions options(double t_end) {
  return {.end_time_s = t_end, .step_s = 2e-4, .log_interval_s = 0.005};
}

// The tool's displacement from X^d along the inward normal z_c: z_c . (p^d - p) [m].
double normal_yield(const StaticPush& p, const DynamicModel& dm, const JointVector& q) {
  return p.R_c0.row(2).dot(p.X_0E_desired.translation() -
                           forward_kinematics(dm.kinematics, q).translation());
}
double tangential_yield(const StaticPush& p, const DynamicModel& dm, const JointVector& q) {
  return p.R_c0.row(0).dot(p.X_0E_desired.translation() -
                           forward_kinematics(dm.kinematics, q).translation());
}

// X^d is 3 mm inside the plane; the spring environment pushes back; at rest the tool exerts
// F = k_e delta and has yielded d along the normal: F / d is the robot's normal stiffness.
double measured_normal_stiffness(const Controller& c, const StaticPush& p, const DynamicModel& dm,
                                 double* tangential) {
  const SimulationResult r = simulate(p.plant, c, p.initial, options(5.0));
  EXPECT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  EXPECT_LT(r.qd_rad_s.norm(), 1e-3);  // settled (the stiffness check below is the assertion)
  if (tangential) *tangential = tangential_yield(p, dm, r.q_rad);
  return r.trace.back().measured_force_N / normal_yield(p, dm, r.q_rad);
}

StaticPushOptions push_options() {
  StaticPushOptions o;
  o.penetration_m = 0.003;
  return o;
}

TEST(ActiveStiffness, StaticPushMeasuresTheProgrammedCartesianStiffness) {
  const DynamicModel dm = robot();
  const StaticPush p =
      make_static_push(dm, ControlSpace::planar, pose(), planar_plane_normal(kB0), push_options());
  const auto hold = std::make_shared<HoldJointReference>(pose());
  for (double K_n : {1000.0, 4000.0}) {
    const ActiveStiffnessController c(dm, kPlanarFreeJoints, ControlSpace::planar, p.R_c0, hold,
                                      Eigen::VectorXd(Eigen::Vector3d(3000, K_n, 200)),
                                      Eigen::VectorXd(Eigen::Vector3d(60, 60, 5)));
    double tangential = 0;
    const double k = measured_normal_stiffness(c, p, dm, &tangential);
    EXPECT_NEAR(k, K_n, 0.01 * K_n);
    // no tangential force, no tangential yield: F / K_n normal, ~0 along the plane
    EXPECT_LT(std::abs(tangential), 0.02 * (1e3 * 0.003 * 2000 / (K_n + 2000)) / K_n);
  }
}

TEST(ActiveStiffness, JointStiffnessIsJTransposeKcJ) {
  const DynamicModel dm = robot();
  const StaticPush p = make_static_push(dm, ControlSpace::planar, pose(), planar_plane_normal(kB0));
  const auto hold = std::make_shared<HoldJointReference>(pose());
  const ActiveStiffnessController c(dm, kPlanarFreeJoints, ControlSpace::planar, p.R_c0, hold,
                                    Eigen::VectorXd(Eigen::Vector3d(3000, 1000, 200)),
                                    Eigen::VectorXd(Eigen::Vector3d(60, 60, 5)));
  // Independent: K_q dq = J^T K_c J dq with J dq from finite differences of the pose.
  const Eigen::MatrixXd Kq = c.joint_stiffness(0);
  EXPECT_LT((Kq - Kq.transpose()).norm(), 1e-9 * Kq.norm());
  const double h = 1e-7;
  Eigen::MatrixXd Jfd(3, 3);
  for (int k = 0; k < 3; ++k) {
    JointVector qp = pose(), qm = pose();
    qp[kPlanarFreeJoints[k]] += h;
    qm[kPlanarFreeJoints[k]] -= h;
    const Pose Xp = forward_kinematics(dm.kinematics, qp),
               Xm = forward_kinematics(dm.kinematics, qm);
    const Eigen::Vector3d dp = (Xp.translation() - Xm.translation()) / (2 * h);
    Jfd(0, k) = p.R_c0.row(0).dot(dp);
    Jfd(1, k) = p.R_c0.row(2).dot(dp);
    Jfd(2, k) = 1.0;  // phi = theta2 + theta3 + theta5
  }
  const Eigen::MatrixXd expected =
      Jfd.transpose() * Eigen::Vector3d(3000, 1000, 200).asDiagonal() * Jfd;
  EXPECT_LT((Kq - expected).norm(), 1e-5 * expected.norm());
}

TEST(Impedance, WithoutForceMeasurementTheStaticPushMeasuresK) {
  const DynamicModel dm = robot();
  const StaticPush p =
      make_static_push(dm, ControlSpace::planar, pose(), planar_plane_normal(kB0), push_options());
  for (double K_n : {800.0, 2500.0}) {
    const ImpedanceController c(dm, kPlanarFreeJoints, p.reference,
                                Eigen::VectorXd(Eigen::Vector3d(3000, K_n, 200)),
                                Eigen::VectorXd(Eigen::Vector3d(200, 150, 5)));
    const double k = measured_normal_stiffness(c, p, dm, nullptr);
    EXPECT_NEAR(k, K_n, 0.01 * K_n);
  }
}

// Fig. 2.9: the filter Lambda d_dd + B d_d + K d = F, the tool yielding by d, on the spring
// of the environment: F = k_e (d0 - d), so Lambda d_dd + B d_d + (K + k_e) d = k_e d0, a
// second-order step response we write in closed form.
TEST(Impedance, WithForceMeasurementTheToolFollowsTheProgrammedZStepResponse) {
  const DynamicModel dm = robot();
  const StaticPushOptions po = push_options();
  const StaticPush p =
      make_static_push(dm, ControlSpace::planar, pose(), planar_plane_normal(kB0), po);
  const double Lambda = 2.0, B = 60.0, K = 1000.0, k_e = po.stiffness_N_m, d0 = po.penetration_m;
  ImpedanceParameters Z{Eigen::Vector2d(Lambda, Lambda), Eigen::Vector2d(B, B),
                        Eigen::Vector2d(K, K)};
  const DnlGains inner{Eigen::Vector3d::Constant(25000), Eigen::Vector3d::Constant(158)};
  const AdmittanceImpedanceController c(dm, kPlanarFreeJoints, p.reference, Z, inner);
  const SimulationResult r = simulate(p.plant, c, p.initial, options(1.0));
  ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
  const double wn = std::sqrt((K + k_e) / Lambda), zeta = B / (2 * std::sqrt((K + k_e) * Lambda));
  const double wd = wn * std::sqrt(1 - zeta * zeta), d_inf = k_e * d0 / (K + k_e);
  double worst = 0;
  for (const TraceSample& s : r.trace) {
    const double t = s.t_s;
    const double predicted =
        d_inf *
        (1 - std::exp(-zeta * wn * t) * (std::cos(wd * t) + zeta * wn / wd * std::sin(wd * t)));
    worst = std::max(worst, std::abs(normal_yield(p, dm, s.q_rad) - predicted));
  }
  EXPECT_LT(worst, 0.02 * d_inf);
  // and the overshoot the closed form has is there (the test can tell a first-order lag)
  double peak = 0;
  for (const TraceSample& s : r.trace) peak = std::max(peak, normal_yield(p, dm, s.q_rad));
  EXPECT_GT(peak, 1.1 * d_inf);
}

TEST(ExternalHybrid, SteadyForceIsTheDesiredForceWhateverTheStiffness) {
  const DynamicModel dm = robot();
  for (double k_e : {2000.0, 6000.0}) {
    StaticPushOptions po;
    po.penetration_m = 0.001;
    po.stiffness_N_m = k_e;
    const StaticPush p =
        make_static_push(dm, ControlSpace::planar, pose(), planar_plane_normal(kB0), po);
    const DnlGains inner{Eigen::Vector3d::Constant(25000), Eigen::Vector3d::Constant(158)};
    ExternalForceLoopGains fg;
    fg.C_p_m_N = 0;
    fg.C_i_m_N_s = 1e-3;
    fg.F_desired_N = 10;
    const ExternalHybridController c(dm, kPlanarFreeJoints, p.reference, inner, fg);
    const SimulationResult r = simulate(p.plant, c, p.initial, options(4.0));
    ASSERT_EQ(r.summary.status, SimulationStatus::completed) << r.summary.message;
    EXPECT_NEAR(r.trace.back().measured_force_N, fg.F_desired_N, 0.01) << "k_e = " << k_e;
    EXPECT_GT(std::abs(r.trace.front().measured_force_N - fg.F_desired_N),
              1.0);  // it did have to move
    EXPECT_LT(std::abs(tangential_yield(p, dm, r.q_rad)),
              1e-5);  // position-controlled along the plane
  }
}

}  // namespace
}  // namespace puma

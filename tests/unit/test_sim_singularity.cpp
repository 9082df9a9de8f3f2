// Numerical edge cases (issue 9): closed-loop simulations driven into a singularity (the
// elbow reach boundary, the Euler representation singularity, the wrist) must end with a status
// naming the time and the cause, never with a NaN in the trace. Oracle: the geometry of the reach
// boundary for the failure time.
#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "puma560/control/hybrid_controller.hpp"
#include "puma560/control/task_reference.hpp"
#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/sim/simulate.hpp"

namespace puma {
namespace {

KinematicParameters params() { return kinematic_parameters(default_model()); }

// Arm in the x0-z0 plane (theta1 = theta4 = theta6 = 0): the tool z axis turns with
// theta2 + theta3 + theta5 and is z0 at sum 0 and -z0 at sum pi.
JointVector planar_pitch(double q2, double q3, double sum) {
  return (JointVector() << 0, q2, q3, 0, sum - q2 - q3, 0).finished();
}

// A free-motion reference for all six joints: the tool orientation fixed, the tool point
// moving from p0 along `direction` at constant speed after a smooth start (the speed ramps
// up over t_ramp as 3x^2 - 2x^3, x = t / t_ramp).
class LineReference final : public TaskReference {
 public:
  LineReference(Pose X0, const Eigen::Vector3d& direction, double speed_m_s, double t_ramp_s)
      : X0_(std::move(X0)), u_(direction.normalized()), v_(speed_m_s), T_(t_ramp_s) {}
  ControlSpace space() const noexcept override { return ControlSpace::spatial; }
  ReferenceSample sample(double t) const override {
    // s(t): distance travelled; speed ramps as v (3 (t/T)^2 - 2 (t/T)^3) up to T.
    double s = 0, sd = 0, sdd = 0;
    if (t < T_) {
      const double x = t / T_;
      s = v_ * T_ * (x * x * x - 0.5 * x * x * x * x);
      sd = v_ * (3 * x * x - 2 * x * x * x);
      sdd = v_ / T_ * (6 * x - 6 * x * x);
    } else {
      s = v_ * T_ * 0.5 + v_ * (t - T_);
      sd = v_;
    }
    ReferenceSample r;
    r.desired.t_s = t;
    r.desired.p_0E_m = X0_.translation() + s * u_;
    r.desired.v_0E_m_s = sd * u_;
    r.desired.a_0E_m_s2 = sdd * u_;
    r.desired.R_0E = X0_.linear();
    fill_euler_zyz(r.desired);
    return r;
  }

 private:
  Pose X0_;
  Eigen::Vector3d u_;
  double v_, T_;
};

// A reference that holds the position and turns the orientation about a fixed axis (frame 0)
// by `angle_rad` in `duration_s`, rest to rest (quintic a(t) = A (10x^3 - 15x^4 + 6x^5),
// x = t / D), then holds it.
class TurnReference final : public TaskReference {
 public:
  TurnReference(Pose X0, const Eigen::Vector3d& axis_0, double angle_rad, double duration_s)
      : X0_(std::move(X0)), k_(axis_0.normalized()), A_(angle_rad), D_(duration_s) {}
  ControlSpace space() const noexcept override { return ControlSpace::spatial; }
  double angle(double t) const {
    const double x = std::min(t / D_, 1.0);
    return A_ * x * x * x * (10 - 15 * x + 6 * x * x);
  }
  ReferenceSample sample(double t) const override {
    const double x = std::min(t / D_, 1.0);
    const double ad = A_ / D_ * 30 * x * x * (1 - x) * (1 - x);
    const double add = A_ / (D_ * D_) * 60 * x * (1 - x) * (1 - 2 * x);
    ReferenceSample r;
    r.desired.t_s = t;
    r.desired.p_0E_m = X0_.translation();
    r.desired.R_0E = Eigen::AngleAxisd(angle(t), k_).toRotationMatrix() * X0_.linear();
    r.desired.w_0E_rad_s = ad * k_;
    r.desired.wd_0E_rad_s2 = add * k_;
    fill_euler_zyz(r.desired);
    return r;
  }

 private:
  Pose X0_;
  Eigen::Vector3d k_;
  double A_, D_;
};

// The spatial DNL law with the thesis gains (Kp = 25000, Kv = 158) and an exact model,
// friction off in plant and model (it plays no part in a singularity, and without its stiff
// smooth sign a 0.5 ms RK4 step is accurate: |h lambda| = 0.08 for the 158 rad/s loop).
SimulationResult run_dnl(const std::shared_ptr<const TaskReference>& ref, const JointVector& q0,
                         double end_s) {
  SimulationModel sm;
  sm.robot = dynamic_model(default_model());
  sm.robot.options.include_friction = false;
  const DynamicModel estimate = sm.robot;
  DnlGains g;
  g.Kp = TaskVector::Constant(6, 25000);
  g.Kv = TaskVector::Constant(6, 158);
  const HybridController ctl(estimate, kAllJoints, ref, g, ForceLoopGains{});
  InitialState x0;
  x0.q_rad = q0;
  SimulationOptions o;
  o.end_time_s = end_s;
  o.step_s = 5e-4;
  o.log_interval_s = 1e-2;
  return simulate(sm, ctl, x0, o);
}

void expect_reported_not_nan(const SimulationResult& r, double end_s) {
  EXPECT_NE(r.summary.status, SimulationStatus::completed) << r.summary.message;
  EXPECT_GT(r.summary.end_time_s, 0.0);
  EXPECT_LT(r.summary.end_time_s, end_s);
  EXPECT_FALSE(r.summary.quantity.empty());
  EXPECT_NE(r.summary.message.find("t = "), std::string::npos) << r.summary.message;
  EXPECT_TRUE(std::isfinite(r.summary.value));
  ASSERT_FALSE(r.trace.empty());
  for (const TraceSample& s : r.trace) {
    ASSERT_TRUE(s.q_rad.allFinite() && s.qd_rad_s.allFinite() && s.tau_N_m.allFinite() &&
                s.p_0E_m.allFinite())
        << "t = " << s.t_s;
    EXPECT_LE(s.t_s, r.summary.end_time_s);
  }
  EXPECT_TRUE(r.q_rad.allFinite() && r.qd_rad_s.allFinite());
}

TEST(SimSingularity, StretchingTheArmBeyondReachIsReportedAtTheElbowSingularity) {
  // Start well inside the workspace, elbow bent, and pull the tool straight away from the
  // shoulder at 0.1 m/s: the desired point leaves the reach sphere; the arm stretches into
  // the elbow singularity (sigma_min of J -> 0) and the run must stop there with a status.
  const auto p = params();
  const JointVector q0 = (JointVector() << 0.1, -0.6, 0.9, 0.3, 0.7, 0.2).finished();
  const Pose X0 = forward_kinematics(p, q0);
  const LinkFrames f = link_frames(p, q0);
  const Eigen::Vector3d shoulder = f.X_0i[1].translation() + p.d3_m * f.X_0i[1].linear().col(2);
  const Eigen::Vector3d out = X0.translation() - shoulder;
  // The wrist centre moves in the arm plane (perpendicular to z2 through this shoulder point),
  // at a distance from it of at most a2 + sqrt(a3^2 + d4^2), reached with the elbow stretched;
  // it starts at |out| (l6 = 0: the tool point is the wrist centre).
  const double reach = p.a2_m + p.elbow_radius_m;
  const double gap = reach - out.norm();
  ASSERT_GT(gap, 0.05);
  const double speed = 0.2, ramp = 0.2;
  const auto ref = std::make_shared<LineReference>(X0, out, speed, ramp);
  const double t_boundary =
      ramp + (gap - 0.5 * speed * ramp) / speed;  // desired point at the bound
  const double end = t_boundary + 1.0;
  const SimulationResult r = run_dnl(ref, q0, end);
  EXPECT_NO_FATAL_FAILURE(expect_reported_not_nan(r, end));
  // It cannot stop much before the desired point reaches the reach bound (the arm tracks
  // up to the boundary region) and stops within the 1 s after it.
  EXPECT_GT(r.summary.end_time_s, t_boundary - 0.5) << r.summary.message;
}

// Arm in the x0-z0 plane with the tool z axis tilted 0.4 rad from z0; the axis that turns it
// back toward z0.
struct TiltedTool {
  JointVector q0;
  Pose X0;
  Eigen::Vector3d axis;
  double beta0 = 0;
};
TiltedTool tilted_tool() {
  TiltedTool t;
  t.q0 = planar_pitch(-0.5, 1.2, 0.4);
  t.X0 = forward_kinematics(params(), t.q0);
  const Eigen::Vector3d zE = t.X0.linear().col(2);
  t.axis = zE.cross(Eigen::Vector3d::UnitZ()).normalized();
  t.beta0 = std::acos(zE.z());
  return t;
}

TEST(SimSingularity, TurningTheToolOntoTheEulerSingularityIsReportedNotNaN) {
  // The tool is turned by beta0 about a horizontal axis, onto z0, and held there: the desired
  // beta reaches 0, where the Z-Y-Z representation of the orientation degenerates; the
  // controller cannot form its task coordinates and the run reports it.
  const TiltedTool tool = tilted_tool();
  ASSERT_NEAR(tool.beta0, 0.4, 1e-12);
  const double D = 1.0;
  const auto ref = std::make_shared<TurnReference>(tool.X0, tool.axis, tool.beta0, D);
  // t_trip: where the desired |sin beta| reaches the 1e-6 guard (bisection on the turned
  // angle, which is monotonic: sin(beta0 - a(t)) = 1e-6).
  double lo = 0, hi = D;
  for (int i = 0; i < 100; ++i)
    ((tool.beta0 - ref->angle(0.5 * (lo + hi)) > 1e-6) ? lo : hi) = 0.5 * (lo + hi);
  const double t_trip = 0.5 * (lo + hi);
  ASSERT_GT(t_trip, 0.9 * D);
  const double end = D + 0.5;
  const SimulationResult r = run_dnl(ref, tool.q0, end);
  EXPECT_NO_FATAL_FAILURE(expect_reported_not_nan(r, end));
  EXPECT_NE(r.summary.message.find("Euler"), std::string::npos) << r.summary.message;
  // The desired orientation trips the guard at t_trip; the actual one, lagging by the
  // tracking error, later. The run stops at the first RK4 stage past the first of the two.
  EXPECT_GT(r.summary.end_time_s, t_trip - 1e-3) << r.summary.message;
  EXPECT_LT(r.summary.end_time_s, t_trip + 0.05) << r.summary.message;
}

TEST(SimSingularity, TurningTheToolThroughTheEulerSingularityStaysFinite) {
  // The same turn continued 0.2 rad past z0: beta passes through 0 between two integration
  // stages, where no sample sees |sin beta| <= 1e-6. Either the guard trips (reported), or
  // the run goes on, and then the Euler error, which jumps by pi in alpha and gamma at the
  // crossing, must still drive the arm to the desired orientation (no silent wrong answer).
  const TiltedTool tool = tilted_tool();
  const double D = 1.0;
  const auto ref = std::make_shared<TurnReference>(tool.X0, tool.axis, tool.beta0 + 0.2, D);
  const double end = D + 0.5;
  const SimulationResult r = run_dnl(ref, tool.q0, end);
  for (const TraceSample& s : r.trace)
    ASSERT_TRUE(s.q_rad.allFinite() && s.qd_rad_s.allFinite()) << s.t_s;
  if (r.summary.status == SimulationStatus::completed) {
    const Eigen::Matrix3d R = forward_kinematics(params(), r.q_rad).linear();
    const Eigen::Matrix3d Rd = ref->sample(end).desired.R_0E;
    EXPECT_LT(Eigen::AngleAxisd(Rd.transpose() * R).angle(), 1e-3);
    EXPECT_LT((forward_kinematics(params(), r.q_rad).translation() - tool.X0.translation()).norm(),
              1e-3);
  } else {
    EXPECT_NO_FATAL_FAILURE(expect_reported_not_nan(r, end));
  }
}

TEST(SimSingularity, DrivingTheWristIntoItsSingularityIsReportedNotNaN) {
  // theta5 from 0.6 rad to 0 by turning the tool about joint 5's axis (z of frame 5, which
  // only joint 5 changes; the tool point, the wrist centre at l6 = 0, does not move), then
  // held there: the arm converges onto s5 = 0, where S J_c = J loses rank, and the law
  // must stop with a status rather than divide by a vanishing singular value.
  const auto p = params();
  const JointVector q0 = (JointVector() << 0.3, -0.7, 1.0, 0.5, 0.6, -0.2).finished();
  const LinkFrames f = link_frames(p, q0);
  const Pose X0 = forward_kinematics(p, q0);
  const Eigen::Vector3d z5 = f.X_0i[4].linear().col(2);
  const double D = 1.0;
  const auto ref = std::make_shared<TurnReference>(X0, z5, -0.6, D);
  // The desired path is the motion of joint 5 alone (an independent check of the reference)
  // and stays clear of the Euler singularity, so the wrist is what this test is about.
  for (int i_t = 0; i_t * 0.05 <= D; ++i_t) {
    const double t = i_t * 0.05;
    JointVector q = q0;
    q[4] = 0.6 + ref->angle(t);
    const ReferenceSample s = ref->sample(t);
    ASSERT_LT((forward_kinematics(p, q).linear() - s.desired.R_0E).cwiseAbs().maxCoeff(), 1e-12)
        << t;
    ASSERT_TRUE(s.desired.euler_defined);
    ASSERT_GT(std::sin(s.desired.euler.beta_rad), 0.1);
  }
  const double end = D + 1.0;
  const SimulationResult r = run_dnl(ref, q0, end);
  EXPECT_NO_FATAL_FAILURE(expect_reported_not_nan(r, end));
  EXPECT_NE(r.summary.message.find("singular"), std::string::npos) << r.summary.message;
  EXPECT_GT(r.summary.end_time_s, 0.8 * D) << r.summary.message;
  // Up to the stop the arm tracked the turn: theta5 near 0 at the end.
  EXPECT_LT(std::abs(r.q_rad[4]), 0.05) << r.q_rad.transpose();
}

}  // namespace
}  // namespace puma

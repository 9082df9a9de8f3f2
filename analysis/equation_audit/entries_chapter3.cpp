// Audit entries of thesis chapter 3 (3.1)-(3.65): the planar task's trajectory (3.1)-(3.16),
// the DNL/PID law (3.17)-(3.29), the planar compliance frame (3.30)-(3.37), the passive law
// (3.38)-(3.53), the sphere task (3.54)-(3.55) and the 3-D compliance frame (3.56)-(3.65).
// The laws are audited on the planar reduced model (lib/puma560/planar, checked against the 6-DOF
// dynamics): the printed law is applied to the model, and the closed-loop property the thesis
// states is compared with what the model does. Trajectories are compared with
// lib/puma560/trajectory and finite differences.
#include <cmath>

#include <Eigen/Dense>

#include "audit_entry.hpp"
#include "audit_math.hpp"
#include "puma560/kinematics/differential_inverse.hpp"
#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/planar/planar_dynamics.hpp"
#include "puma560/planar/planar_forward_kinematics.hpp"
#include "puma560/planar/planar_jacobian.hpp"
#include "puma560/planar/planar_parameters.hpp"
#include "puma560/trajectory/bang_bang.hpp"
#include "puma560/trajectory/planar_task.hpp"

namespace puma::equation_audit {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using Eigen::VectorXd;
using Mat6 = Eigen::Matrix<double, 6, 6>;
using Vec6 = Eigen::Matrix<double, 6, 1>;

AuditEntry entry(std::string id, std::vector<std::string> numbers, std::string computes) {
  return make_entry("3", std::move(id), std::move(numbers), std::move(computes));
}
AuditEntry definition(std::string id, std::vector<std::string> numbers, std::string computes,
                      std::string reason) {
  return make_definition(entry(std::move(id), std::move(numbers), std::move(computes)),
                         std::move(reason));
}
double in(double x, double lo, double hi) {
  return lo + (hi - lo) * 0.5 * (x + 1);
}  // x in [-1, 1]

// ---- trajectory ---------------------------------------------------------------------------

// A random planar task near the default geometry and a time in the requested phase.
PlanarTaskParameters random_task(const AuditState& s) {
  PlanarTaskParameters p;
  p.centre_x_m = in(s.x(0), 0.5, 0.8);
  p.centre_z_m = in(s.x(1), 0.0, 0.3);
  p.radius_m = in(s.x(2), 0.05, 0.15);
  p.plane_angle_rad = in(s.x(3), -0.6, 0.6);
  p.free_duration_s = in(s.x(4), 2, 4);
  p.free_acceleration_time_s = in(s.x(5), 0.2, 0.9);
  p.sliding_duration_s = in(s.x(6), 4, 8);
  p.sliding_acceleration_time_s = in(s.x(7), 0.3, 1.8);
  p.sliding_end_r_m = -p.radius_m;
  return p;
}
PlanarTaskSample task_sample(const AuditState& s, double t) {
  const PlanarTrajectory traj = make_planar_trajectory(random_task(s), 0.1501);
  return planar_task_sample(traj, t);
}
double polar_angle_of_tool_axis(const Matrix3d& R) { return std::atan2(R(2, 2), R(0, 2)); }

// The printed bang-bang of (3.3)-(3.6) for alpha, with alpha0, alpha_f, t_f, t1.
struct PrintedBangBang {
  double a0, af, tf, t1;
  Vector3d at(double t) const {
    const double v = -(af - a0) / (tf - t1), a = v / t1;
    if (t <= t1) return {a0 - 0.5 * a * t * t, -a * t, -a};
    if (t <= tf - t1) return {a0 - v * (t - t1 / 2), -v, 0};
    return {af + 0.5 * a * (t - tf) * (t - tf), a * (t - tf), a};
  }
};

// ---- planar model and laws ------------------------------------------------------------------

struct Planar {
  PlanarParameters p;
  PlanarJoints q, qd;
  Matrix3d A, C, J, Jdot;
  Vector3d g, X, Xdot;
  Vector3d H() const { return C * qd + g; }
};
Planar planar(const AuditContext& c, const AuditState& s) {
  Planar m;
  const PlanarDynamicParameters dp = c.planar_with_tool(s.l6);
  m.p = dp.kinematics;
  m.q = planar_joints_of(s.q);
  m.qd = planar_joints_of(s.qd);
  const PlanarDynamicTerms t = planar_dynamic_terms(dp, m.q, m.qd);
  m.A = t.A;
  m.C = t.C;
  m.g = t.g;
  m.J = planar_jacobian(m.p, m.q);
  m.Jdot = planar_jacobian_derivative(m.p, m.q, m.qd);
  m.X = planar_forward_kinematics(m.p, m.q);
  m.Xdot = m.J * m.qd;
  return m;
}
bool planar_regular(const AuditContext& c, const AuditState& s) {
  return std::abs(planar_jacobian_determinant(planar_parameters(c.kinematics(s.l6)),
                                              planar_joints_of(s.q))) > 0.01;
}
// Reference motion and gains read from x.
struct Reference {
  Vector3d Xd, Xd_dot, Xd_ddot;
  Matrix3d Kp, Kv, Lambda, KD;
};
Reference reference_of(const Planar& m, const AuditState& s) {
  Reference r;
  r.Xd = m.X + 0.05 * s.x.segment<3>(0);
  r.Xd_dot = 0.5 * s.x.segment<3>(3);
  r.Xd_ddot = 2 * s.x.segment<3>(6);
  r.Kp = Matrix3d::Zero();
  r.Kv = r.Lambda = r.KD = r.Kp;
  for (int i = 0; i < 3; ++i) {
    r.Kp(i, i) = in(s.x(9 + i), 1e2, 3e4);
    r.Kv(i, i) = in(s.x(12 + i), 10, 300);
    r.Lambda(i, i) = in(s.x(15 + i), 10, 600);
    r.KD(i, i) = in(s.x(18 + i), 10, 600);
  }
  return r;
}
// Selection of contact mode (row 1, z, force-controlled) when x(21) > 0, else free motion.
Matrix3d selection(const AuditState& s) {
  Matrix3d S = Matrix3d::Identity();
  if (s.x(21) > 0) S(1, 1) = 0;
  return S;
}
// The plant (3.50) without friction: q_ddot = A^-1 (Γ - H - J^T F_e).
Vector3d plant(const Planar& m, const Vector3d& tau, const Vector3d& F_e) {
  return m.A.ldlt().solve(tau - m.H() - m.J.transpose() * F_e);
}

// ---- spatial -------------------------------------------------------------------------------

bool spatial_regular(const AuditContext& c, const AuditState& s) {
  const KinematicParameters k = c.kinematics(s.l6);
  const Matrix3d R = forward_kinematics_dh(k, s.q).rotation();
  return std::abs(R(2, 2)) < 0.98 && std::abs(geometric_jacobian(k, s.q).determinant()) > 1e-3;
}
// A compliance frame: R_c0(t) = (Exp(t [w_c]) R_0c)^T, frame 0 components of w_c; moving when
// `moving`.
struct Compliance {
  Matrix3d R_0c;
  Vector3d w_c;
  Matrix3d R_c0(double t) const {
    return (Eigen::AngleAxisd(t * w_c.norm(), w_c.normalized()).toRotationMatrix() * R_0c)
        .transpose();
  }
};
Compliance compliance(const AuditState& s, bool moving) {
  Compliance c;
  c.R_0c = rotation_zyz(kPi * s.x(0), 0.5 + 0.4 * s.x(1), kPi * s.x(2));
  c.w_c = moving ? Vector3d(s.x.segment<3>(3)) : Vector3d(1e-30, 0, 0);
  return c;
}
// (3.56) as the reference defines it: (R_c0 p, Euler(R_c0 R_0E)).
VectorXd compliance_pose(const KinematicParameters& k, const JointVector& q, const Matrix3d& R_c0) {
  const Pose X = forward_kinematics_dh(k, q);
  return join({VectorXd(R_c0 * X.translation()), VectorXd(euler_zyz_printed(R_c0 * X.rotation()))});
}
bool compliance_regular(const AuditContext& c, const AuditState& s) {
  if (!spatial_regular(c, s)) return false;
  const Matrix3d R =
      compliance(s, true).R_c0(0) * forward_kinematics_dh(c.kinematics(s.l6), s.q).rotation();
  return std::abs(R(2, 2)) < 0.98;
}
// P of (3.61)-(3.63) as printed: diag(R_c0, cE^-1 R_c0 0E).
Mat6 printed_P(const KinematicParameters& k, const JointVector& q, const Matrix3d& R_c0) {
  const Matrix3d R = forward_kinematics_dh(k, q).rotation();
  const Vector3d e0 = euler_zyz_printed(R), ec = euler_zyz_printed(R_c0 * R);
  Mat6 P = Mat6::Zero();
  P.topLeftCorner<3, 3>() = R_c0;
  P.bottomRightCorner<3, 3>() = euler_rate_matrix_printed(ec(0), ec(1)).inverse() * R_c0 *
                                euler_rate_matrix_printed(e0(0), e0(1));
  return P;
}
Mat6 analytic_J(const KinematicParameters& k, const JointVector& q) {
  return analytic_jacobian(k, q).J;
}

// The tests of the library's planar task (lib/puma560/trajectory/planar_task.hpp).
std::vector<std::string> planar_task_tests() {
  return {"TrajectoryPlanarTask.OrientationFollowsEq32AndTheToolIsAlongTheInwardNormalInContact",
          "TrajectoryPlanarTask.VelocitiesAndAccelerationsAreFiniteDifferencesIncludingAngular"};
}

// Thesis §3.3.2.1, the trajectory of the first phase (the free semicircle): (3.1)-(3.9).
void add_section_3_3_2_1_semicircle_trajectory(std::vector<AuditEntry>& out) {
  // (3.1)-(3.2): against the library's planar task in phase 1.
  {
    AuditEntry e =
        entry("(3.1)-(3.2)", {"3.1", "3.2"}, "semicircle position and tool orientation of phase 1");
    e.printed_text = "xE = O''x + ρ cos α, zE = O''z + ρ sin α, yE = d2 + d3;  β = ½ (α + β0 - π)";
    e.notation_note =
        "β is the polar angle of the tool axis z_E in the (x0, z0) plane (π/2 - φ, φ = θ2 + θ3 + "
        "θ5 of (D.3))";
    e.printed = [](const AuditContext&, const AuditState& s) {
      const PlanarTaskParameters p = random_task(s);
      const PlanarTrajectory traj = make_planar_trajectory(p, 0.1501);
      const double t = in(s.x(8), 0, p.free_duration_s), alpha = evaluate(traj.alpha, t).s;
      return VectorXd(Eigen::Vector4d(p.centre_x_m + p.radius_m * std::cos(alpha), 0.1501,
                                      p.centre_z_m + p.radius_m * std::sin(alpha),
                                      0.5 * (alpha + p.plane_angle_rad - kPi)));
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      const PlanarTaskParameters p = random_task(s);
      const PlanarTaskSample x = task_sample(s, in(s.x(8), 0, p.free_duration_s));
      const double beta_printed = 0.0;  // compared modulo 2π below
      (void)beta_printed;
      const PlanarTrajectory traj = make_planar_trajectory(p, 0.1501);
      const double alpha = evaluate(traj.alpha, in(s.x(8), 0, p.free_duration_s)).s;
      const double b = 0.5 * (alpha + p.plane_angle_rad - kPi);
      return VectorXd(Eigen::Vector4d(x.cartesian.p_0E_m.x(), x.cartesian.p_0E_m.y(),
                                      x.cartesian.p_0E_m.z(),
                                      b + wrap(polar_angle_of_tool_axis(x.cartesian.R_0E) - b)));
    };
    e.tests = planar_task_tests();
    out.push_back(e);
  }
  for (int k = 0; k < 3; ++k) {
    const std::string n = "3." + std::to_string(3 + k);
    AuditEntry e =
        entry("(" + n + ")", {n},
              std::string("bang-bang profile of α, ") + (k == 0   ? "acceleration phase"
                                                         : k == 1 ? "constant-rate phase"
                                                                  : "deceleration phase"));
    e.printed_text = k == 0 ? "α = α0 - ½ aα t², α̇ = -aα t, α̈ = -aα (0 ≤ t ≤ t1)"
                     : k == 1
                         ? "α = α0 - vα (t - t1/2), α̇ = -vα, α̈ = 0 (t1 ≤ t ≤ tf - t1)"
                         : "α = αf + ½ aα (t - tf)², α̇ = aα (t - tf), α̈ = aα (tf - t1 ≤ t ≤ tf)";
    e.reading_note =
        "with vα, aα of (3.6) for any α0, αf (the end values of (3.6) are audited there)";
    e.printed = [k](const AuditContext&, const AuditState& s) {
      const PrintedBangBang b{kPi * s.x(0), kPi * s.x(1), in(s.x(2), 1, 5), 0};
      PrintedBangBang bb = b;
      bb.t1 = in(s.x(3), 0.05, 0.5) * b.tf;
      const double t = k == 0   ? in(s.x(4), 0, bb.t1)
                       : k == 1 ? in(s.x(4), bb.t1, bb.tf - bb.t1)
                                : in(s.x(4), bb.tf - bb.t1, bb.tf);
      return VectorXd(bb.at(t));
    };
    e.reference = [k](const AuditContext&, const AuditState& s) {
      const double tf = in(s.x(2), 1, 5), t1 = in(s.x(3), 0.05, 0.5) * tf;
      const BangBangProfile prof = bang_bang_profile(kPi * s.x(0), kPi * s.x(1), tf, t1);
      const double t = k == 0   ? in(s.x(4), 0, t1)
                       : k == 1 ? in(s.x(4), t1, tf - t1)
                                : in(s.x(4), tf - t1, tf);
      const ProfileSample v = evaluate(prof, t);
      return VectorXd(Vector3d(v.s, v.s_dot, v.s_ddot));
    };
    e.tests = {"TrajectoryBangBang.MatchesThesisEq33To36ForTheDecreasingSemicircleAngle"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(3.6)", {"3.6"},
                         "end values of α: the semicircle must end where the slide (3.14) starts, "
                         "with its orientation");
    e.printed_text = "vα = -(αf - α0)/(tf - t1), aα = vα/t1, α0 = β0, αf = β0 + π";
    e.corrected_text =
        "α0 = β0 + π, αf = β0 (run the semicircle from B to A, clockwise as the text asks): it "
        "then ends at "
        "r = ρ of (3.13)-(3.14) with β = β0 - π/2";
    e.consequence =
        "as printed the path jumps by 2ρ (the other end of the diameter) and the orientation by "
        "π/2 at the start of the "
        "slide; lib/puma560/trajectory runs α from β0 + π down to β0 (proofs/trajectories.md)";
    e.failure_class = FailureClass::substantive;
    auto mismatch = [](const AuditState& s, bool fixed) {
      const PlanarTaskParameters p = random_task(s);
      const double b0 = p.plane_angle_rad, rho = p.radius_m;
      const double a_end = fixed ? b0 : b0 + kPi;  // αf
      const double beta_end = 0.5 * (a_end + b0 - kPi);
      // end of (3.1) at α = αf against the start of (3.14) at r = r0 = ρ.
      return VectorXd(Vector3d(rho * std::cos(a_end) - rho * std::cos(b0),
                               rho * std::sin(a_end) - rho * std::sin(b0),
                               wrap(beta_end - (b0 - kPi / 2))));
    };
    e.printed = [mismatch](const AuditContext&, const AuditState& s) { return mismatch(s, false); };
    e.corrected = [mismatch](const AuditContext&, const AuditState& s) {
      return mismatch(s, true);
    };
    e.reference = [](const AuditContext&, const AuditState&) { return VectorXd(Vector3d::Zero()); };
    e.tests = {
        "TrajectoryPlanarTask.SemicircleEndsAtRestWhereTheSlidingStartsWithTheSameOrientation"};
    out.push_back(e);
  }
  out.push_back(definition("(3.7)", {"3.7"}, "the phase-1 pose (3.1)-(3.2) restated",
                           "restates (3.1) and (3.2) (with O for O''), audited there"));
  {
    AuditEntry e = entry("(3.8)-(3.9)", {"3.8", "3.9"}, "velocities and accelerations of phase 1");
    e.printed_text =
        "ẋE = -ρ sin α α̇, żE = ρ cos α α̇, β̇ = ½ α̇;  ẍE = -ρ cos α α̇² - ρ sin α α̈, z̈E = -ρ sin α α̇² "
        "+ ρ cos α α̈, β̈ = ½ α̈";
    auto pose = [](const AuditState& s, double t) {
      const PlanarTaskParameters p = random_task(s);
      const double alpha = evaluate(make_planar_trajectory(p, 0.1501).alpha, t).s;
      return VectorXd(Vector3d(p.centre_x_m + p.radius_m * std::cos(alpha),
                               p.centre_z_m + p.radius_m * std::sin(alpha),
                               0.5 * (alpha + p.plane_angle_rad - kPi)));
    };
    auto time = [](const AuditState& s) {
      const PlanarTaskParameters p = random_task(s);
      // inside one bang-bang interval (away from the switching instants, where α̈ jumps)
      const double t1 = p.free_acceleration_time_s, T = p.free_duration_s;
      const int k = s.x(9) < -0.33 ? 0 : s.x(9) < 0.33 ? 1 : 2;
      return k == 0   ? in(s.x(10), 0.01, t1 - 0.01)
             : k == 1 ? in(s.x(10), t1 + 0.01, T - t1 - 0.01)
                      : in(s.x(10), T - t1 + 0.01, T - 0.01);
    };
    e.printed = [time](const AuditContext&, const AuditState& s) {
      const PlanarTaskParameters p = random_task(s);
      const ProfileSample a = evaluate(make_planar_trajectory(p, 0.1501).alpha, time(s));
      const double r = p.radius_m, c = std::cos(a.s), sn = std::sin(a.s);
      Vec6 v;
      v << -r * sn * a.s_dot, r * c * a.s_dot, 0.5 * a.s_dot,
          -r * c * a.s_dot * a.s_dot - r * sn * a.s_ddot,
          -r * sn * a.s_dot * a.s_dot + r * c * a.s_ddot, 0.5 * a.s_ddot;
      return VectorXd(v);
    };
    e.reference = [pose, time](const AuditContext&, const AuditState& s) {
      const double t0 = time(s);
      auto f = [&](double t) { return pose(s, t0 + t); };
      return join({fd1(f), fd2(f, 1e-4)});
    };
    e.tolerance = 1e-5;
    e.tests = {
        "TrajectoryPlanarTask.VelocitiesAndAccelerationsAreFiniteDifferencesIncludingAngular"};
    out.push_back(e);
  }
}

// (3.10)-(3.13): the r profile of phase 2, starting at t_f1.
struct Slide {
  double tf1, T2, t1, t2, r0, rf;
};
Slide slide(const AuditState& s) {
  return Slide{in(s.x(0), 1, 4),     in(s.x(1), 3, 8),       in(s.x(2), 0.2, 0.9),
               in(s.x(3), 0.3, 1.5), in(s.x(4), 0.05, 0.15), -in(s.x(4), 0.05, 0.15)};
}
// The library's r profile at t: (r, ṙ, r̈).
VectorXd lib_r(const AuditState& s, double t) {
  const Slide d = slide(s);
  const ProfileSample v = evaluate(bang_bang_profile(d.r0, d.rf, d.T2, d.t2, d.tf1), t);
  return VectorXd(Vector3d(v.s, v.s_dot, v.s_ddot));
}

// Thesis §3.3.2.2, the trajectory of the second phase: the bang-bang profile of r along the
// diameter AB, (3.10)-(3.13).
void add_section_3_3_2_2_slide_profile(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(3.10)", {"3.10"}, "bang-bang of r, acceleration phase");
    e.printed_text = "r = r0 - ½ ar (t - tf1)², ṙ = -ar (t - tf1), r̈ = -ar, for tf1 ≤ t ≤ t2";
    e.notation_note =
        "the interval must read tf1 ≤ t ≤ tf1 + t2 (t2 is a duration in (3.13), ar = vr/t2)";
    e.printed = [](const AuditContext&, const AuditState& s) {
      const Slide d = slide(s);
      const double vr = -(d.rf - d.r0) / (d.T2 - d.t2), ar = vr / d.t2,
                   t = in(s.x(5), d.tf1, d.tf1 + d.t2);
      return VectorXd(
          Vector3d(d.r0 - 0.5 * ar * (t - d.tf1) * (t - d.tf1), -ar * (t - d.tf1), -ar));
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      const Slide d = slide(s);
      return lib_r(s, in(s.x(5), d.tf1, d.tf1 + d.t2));
    };
    e.tests = {"TrajectoryBangBang.MatchesThesisEq310To313ShiftedToThePhaseStart"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(3.11)", {"3.11"}, "bang-bang of r, constant-rate phase");
    e.printed_text = "r = a0 - vr (t - tf - t1/2), ṙ = -vr, r̈ = 0";
    e.corrected_text = "r = r0 - vr (t - tf1 - t2/2)";
    e.reading_note =
        "a0 read as r0 and tf as tf1 (the only symbols that exist); t1 is the acceleration time of "
        "phase 1";
    e.consequence =
        "as printed r jumps by vr (t1 - t2)/2 at t = tf1 + t2 unless t1 = t2; "
        "lib/puma560/trajectory uses "
        "the continuous form";
    e.failure_class = FailureClass::typo;
    auto r = [](const AuditState& s, bool fixed) {
      const Slide d = slide(s);
      const double vr = -(d.rf - d.r0) / (d.T2 - d.t2),
                   t = in(s.x(5), d.tf1 + d.t2, d.tf1 + d.T2 - d.t2);
      return VectorXd(Vector3d(d.r0 - vr * (t - d.tf1 - (fixed ? d.t2 : d.t1) / 2), -vr, 0));
    };
    e.accept = [](const AuditContext&, const AuditState& s) {
      return std::abs(slide(s).t1 - slide(s).t2) > 0.05;
    };
    e.printed = [r](const AuditContext&, const AuditState& s) { return r(s, false); };
    e.corrected = [r](const AuditContext&, const AuditState& s) { return r(s, true); };
    e.reference = [](const AuditContext&, const AuditState& s) {
      const Slide d = slide(s);
      return lib_r(s, in(s.x(5), d.tf1 + d.t2, d.tf1 + d.T2 - d.t2));
    };
    e.tests = {"TrajectoryBangBang.MatchesThesisEq310To313ShiftedToThePhaseStart"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(3.12)", {"3.12"}, "bang-bang of r, deceleration phase");
    e.printed_text = "r = rf + ½ ar (t - tf2)², ṙ = ar (t - tf2), r̈ = ar";
    e.printed = [](const AuditContext&, const AuditState& s) {
      const Slide d = slide(s);
      const double tf2 = d.tf1 + d.T2, vr = -(d.rf - d.r0) / (d.T2 - d.t2), ar = vr / d.t2,
                   t = in(s.x(5), tf2 - d.t2, tf2);
      return VectorXd(Vector3d(d.rf + 0.5 * ar * (t - tf2) * (t - tf2), ar * (t - tf2), ar));
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      const Slide d = slide(s);
      return lib_r(s, in(s.x(5), d.tf1 + d.T2 - d.t2, d.tf1 + d.T2));
    };
    e.tests = {"TrajectoryBangBang.MatchesThesisEq310To313ShiftedToThePhaseStart"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(3.13)", {"3.13"}, "rate and acceleration of the r profile");
    e.printed_text = "vr = -(rf - r0)/(tf - t2), ar = vr/t2, r0 = ρ, rf = -ρ";
    e.corrected_text = "vr = -(rf - r0)/((tf2 - tf1) - t2): the phase lasts tf2 - tf1";
    e.reading_note = "tf read as the end time tf2 of phase 2 (phase 1 uses tf for its own end)";
    e.consequence =
        "with tf the absolute end time the profile does not reach rf; lib/puma560/trajectory uses "
        "the "
        "phase duration";
    e.failure_class = FailureClass::typo;
    auto v = [](const AuditState& s, bool fixed) {
      const Slide d = slide(s);
      const double T = fixed ? d.T2 : d.tf1 + d.T2, vr = -(d.rf - d.r0) / (T - d.t2);
      return VectorXd(Eigen::Vector2d(vr, vr / d.t2));
    };
    e.printed = [v](const AuditContext&, const AuditState& s) { return v(s, false); };
    e.corrected = [v](const AuditContext&, const AuditState& s) { return v(s, true); };
    e.reference = [](const AuditContext&, const AuditState& s) {
      const Slide d = slide(s);
      const BangBangProfile b = bang_bang_profile(d.r0, d.rf, d.T2, d.t2, d.tf1);
      return VectorXd(Eigen::Vector2d(-b.cruise_rate, -b.acceleration));
    };
    e.tests = {"TrajectoryBangBang.MatchesThesisEq310To313ShiftedToThePhaseStart"};
    out.push_back(e);
  }
}

// Thesis §3.3.2.2, the trajectory of the second phase: the pose on AB and its rates,
// (3.14)-(3.16).
void add_section_3_3_2_2_slide_pose(std::vector<AuditEntry>& out) {
  {
    AuditEntry e =
        entry("(3.14)", {"3.14"}, "position and orientation on the diameter AB (phase 2)");
    e.printed_text = "xE = Ox + r cos β0, yE = d2 + d3, zE = Oz + r sin β0, β = β0 - π/2";
    e.notation_note =
        "O stands for O'' of (3.1); β is the polar angle of z_E (the tool axis is then the inward "
        "normal of the plane)";
    auto t_of = [](const AuditState& s) {
      const PlanarTaskParameters p = random_task(s);
      return in(s.x(8), p.free_duration_s, p.free_duration_s + p.sliding_duration_s);
    };
    e.printed = [t_of](const AuditContext&, const AuditState& s) {
      const PlanarTaskParameters p = random_task(s);
      const PlanarTrajectory traj = make_planar_trajectory(p, 0.1501);
      const double r = evaluate(traj.r, t_of(s)).s, b0 = p.plane_angle_rad;
      return VectorXd(Eigen::Vector4d(p.centre_x_m + r * std::cos(b0), 0.1501,
                                      p.centre_z_m + r * std::sin(b0), b0 - kPi / 2));
    };
    e.reference = [t_of](const AuditContext&, const AuditState& s) {
      const PlanarTaskSample x = task_sample(s, t_of(s));
      const double b = random_task(s).plane_angle_rad - kPi / 2;
      return VectorXd(Eigen::Vector4d(x.cartesian.p_0E_m.x(), x.cartesian.p_0E_m.y(),
                                      x.cartesian.p_0E_m.z(),
                                      b + wrap(polar_angle_of_tool_axis(x.cartesian.R_0E) - b)));
    };
    e.tests = planar_task_tests();
    out.push_back(e);
  }
  for (int second = 0; second < 2; ++second) {
    AuditEntry e = entry(second ? "(3.16)" : "(3.15)", {second ? "3.16" : "3.15"},
                         second ? "accelerations on AB" : "velocities on AB");
    e.printed_text = second ? "ẍE = ṙ cos β0, ÿE = 0, z̈E = ṙ sin β0, φ̈ = 0"
                            : "ẋE = ṙ cos β0, ẏE = 0, żE = ṙ sin β0, β̇ = 0";
    if (second) {
      e.corrected_text = "ẍE = r̈ cos β0, z̈E = r̈ sin β0, β̈ = 0 (a dot missing, φ for β)";
      e.consequence = "none in the library (lib/puma560/trajectory differentiates (3.14) twice)";
      e.reading_note = "the extraction labels the system both (11.8) and (3.16)";
      e.failure_class = FailureClass::typo;
    }
    auto time = [](const AuditState& s) {
      const Slide d = slide(s);
      const int k = s.x(9) < -0.33 ? 0 : s.x(9) < 0.33 ? 1 : 2;
      return k == 0   ? in(s.x(10), d.tf1 + 0.01, d.tf1 + d.t2 - 0.01)
             : k == 1 ? in(s.x(10), d.tf1 + d.t2 + 0.01, d.tf1 + d.T2 - d.t2 - 0.01)
                      : in(s.x(10), d.tf1 + d.T2 - d.t2 + 0.01, d.tf1 + d.T2 - 0.01);
    };
    auto rates = [time, second](const AuditState& s, bool fixed) {
      const VectorXd r = lib_r(s, time(s));
      const double b0 = in(s.x(11), -0.6, 0.6), d = second && fixed ? r(2) : r(1);
      return VectorXd(Eigen::Vector4d(d * std::cos(b0), 0, d * std::sin(b0), 0));
    };
    e.printed = [rates](const AuditContext&, const AuditState& s) { return rates(s, false); };
    if (second)
      e.corrected = [rates](const AuditContext&, const AuditState& s) { return rates(s, true); };
    e.reference = [time, second](const AuditContext&, const AuditState& s) {
      const double b0 = in(s.x(11), -0.6, 0.6), t0 = time(s);
      auto f = [&](double t) {
        const double r = lib_r(s, t0 + t)(0);
        return VectorXd(
            Eigen::Vector4d(0.7 + r * std::cos(b0), 0.1501, 0.15 + r * std::sin(b0), b0 - kPi / 2));
      };
      return second ? fd2(f) : fd1(f);
    };
    e.tolerance = 1e-6;
    e.tests = {
        "TrajectoryPlanarTask.VelocitiesAndAccelerationsAreFiniteDifferencesIncludingAngular"};
    out.push_back(e);
  }
}

// Thesis §3.3.3.1, the DNL/PID hybrid law on the planar model: the task-space dynamics, the DNL
// position law, its error equation and gains, (3.17)-(3.24).
void add_section_3_3_3_1_dnl_position_law(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(3.17)", {"3.17"}, "the robot's dynamics in task space (planar model)");
    e.printed_text = "Γ = A J^-1 (Ẍ - J̇ q̇) + H + J^T F_e";
    e.reading_note =
        "audited on the planar model, where X = (xE, zE, φ) and J is also the geometric Jacobian, "
        "so J^T F_e is unambiguous";
    e.accept = planar_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Vector3d F = 20 * s.x.segment<3>(12);
      const Vector3d Xdd = fd2([&](double t) {
        return VectorXd(
            planar_forward_kinematics(m.p, m.q + t * m.qd + 0.5 * t * t * planar_joints_of(s.qdd)));
      });
      return VectorXd(m.A * m.J.inverse() * (Xdd - m.Jdot * m.qd) + m.H() + m.J.transpose() * F);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return VectorXd(planar_inverse_dynamics(c.planar_with_tool(s.l6), planar_joints_of(s.q),
                                              planar_joints_of(s.qd), planar_joints_of(s.qdd),
                                              20 * s.x.segment<3>(12)));
    };
    e.tolerance = 1e-5;
    e.tests = {"PlanarDynamics.InverseDynamicsEqualsRows235OfNewtonEulerWithFrictionAndToolWrench"};
    out.push_back(e);
  }
  // The DNL law (3.18) with the measured force equal to the actual one, applied to the model.
  auto dnl = [](const Planar& m, const Reference& r, const Matrix3d& S, const Vector3d& F_e) {
    const Vector3d u = r.Xd_ddot + r.Kv * (r.Xd_dot - m.Xdot) + r.Kp * (r.Xd - m.X);
    return Vector3d(m.A * pseudo_inverse(S * m.J) * (u - m.Jdot * m.qd) + m.H() +
                    m.J.transpose() * F_e);
  };
  {
    AuditEntry e =
        entry("(3.18)", {"3.18"}, "DNL position law: the selected task accelerations follow u");
    e.printed_text = "Γ_p = A (S J)^+ (u - J̇ q̇) + H + J^T F_e";
    e.reading_note =
        "compared through its effect on the model: S (J q̈ + J̇ q̇) = S u (exact model, measured F_e "
        "= actual)";
    e.accept = planar_regular;
    e.printed = [dnl](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Reference r = reference_of(m, s);
      const Matrix3d S = selection(s);
      const Vector3d F = 20 * s.x.segment<3>(12), qdd = plant(m, dnl(m, r, S, F), F);
      return VectorXd(S * (m.J * qdd + m.Jdot * m.qd));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Reference r = reference_of(m, s);
      return VectorXd(selection(s) *
                      (r.Xd_ddot + r.Kv * (r.Xd_dot - m.Xdot) + r.Kp * (r.Xd - m.X)));
    };
    e.tolerance = 1e-8;
    e.tests = {"HybridControl.DnlExactModelErrorFollowsTheSecondOrderEquation"};
    out.push_back(e);
  }
  out.push_back(definition("(3.19)-(3.20)", {"3.19", "3.20"},
                           "the PD correction u and its substitution into (3.18)",
                           "definition of u; (3.20) is (3.18) with (3.19) substituted"));
  {
    AuditEntry e = entry("(3.21)", {"3.21"},
                         "closed-loop error in the position-controlled directions, Γ = Γ_p + Γ_F");
    e.printed_text =
        "ë_X + Kv ė_X + Kp e_X = 0 (in the position-controlled directions, exact model)";
    e.corrected_text =
        "S (ë_X + Kv ė_X + Kp e_X) = -S J A^-1 Γ_F (exact model, measured F_e = actual): zero in "
        "free motion, "
        "but in contact the force torque Γ_F = [(I - S) J]^T b couples into the position "
        "directions through the "
        "off-diagonal block of J A^-1 J^T";
    e.consequence =
        "the decoupling claimed for the hybrid law holds only in free motion; in contact the "
        "position error is driven "
        "by the force loop (proofs/hybrid_control.md §2 measures the coupling on the thesis' runs)";
    e.failure_class = FailureClass::substantive;
    e.accept = planar_regular;
    auto lhs = [dnl](const AuditContext& c, const AuditState& s, Vector3d& coupling) {
      const Planar m = planar(c, s);
      const Reference r = reference_of(m, s);
      const Matrix3d S = selection(s);
      const Vector3d F = 20 * s.x.segment<3>(12);
      const Vector3d b(0, 500 * s.x(22), 0);
      const Vector3d Gamma_F = ((Matrix3d::Identity() - S) * m.J).transpose() * b;
      const Vector3d qdd = plant(m, dnl(m, r, S, F) + Gamma_F, F);
      const Vector3d e_ddot = r.Xd_ddot - (m.J * qdd + m.Jdot * m.qd);
      coupling = -S * m.J * m.A.ldlt().solve(Gamma_F);
      return Vector3d(S * (e_ddot + r.Kv * (r.Xd_dot - m.Xdot) + r.Kp * (r.Xd - m.X)));
    };
    e.printed = [](const AuditContext&, const AuditState&) { return VectorXd(Vector3d::Zero()); };
    e.corrected = [lhs](const AuditContext& c, const AuditState& s) {
      Vector3d coupling;
      lhs(c, s, coupling);
      return VectorXd(coupling);
    };
    e.reference = [lhs](const AuditContext& c, const AuditState& s) {
      Vector3d coupling;
      return VectorXd(lhs(c, s, coupling));
    };
    e.tolerance = 1e-8;
    e.tests = {"HybridControl.DnlExactModelErrorFollowsTheSecondOrderEquation"};
    out.push_back(e);
  }
  out.push_back(definition("(3.22)", {"3.22"}, "e_X = X^d - X", "definition of the error"));
  {
    AuditEntry e = entry("(3.23)", {"3.23"},
                         "gains from the damping and natural frequency of the error equation");
    e.printed_text =
        "ë + 2ξω ė + ω² e = 0, Kp = ω², Kv = 2ξω; ξ = 1/2: Kv = √Kp; ξ = √2/2: Kv = √(2 Kp)";
    e.printed = [](const AuditContext&, const AuditState& s) {
      const double Kp = in(s.x(0), 100, 30000);
      return VectorXd(Eigen::Vector2d(std::sqrt(Kp), std::sqrt(2 * Kp)));
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      // Kv giving damping ξ to s² + Kv s + Kp: the roots -ξω ± iω√(1-ξ²), |root| = ω = √Kp.
      const double Kp = in(s.x(0), 100, 30000), w = std::sqrt(Kp);
      return VectorXd(Eigen::Vector2d(2 * 0.5 * w, 2 * std::sqrt(0.5) * w));
    };
    e.tests = {"HybridControl.DnlExactModelErrorFollowsTheSecondOrderEquation"};
    out.push_back(e);
  }
  {
    AuditEntry e = definition(
        "(3.24)", {"3.24"}, "the DNL law with the estimates Â, Ĥ",
        "definition (printed with the label (2.24)); its effect is audited in (3.25)-(3.26)");
    out.push_back(e);
  }
}

// Model error: Â = (1 + x) A, Ĥ = (1 + x) H (every inertial parameter scaled, SPEC.md).
double model_error(const AuditState& s) { return in(s.x(23), 0.2, 1.0); }

// Thesis §3.3.3.1, the DNL/PID hybrid law: its error under model error, the gain rule and the PID
// force law, (3.25)-(3.29).
void add_section_3_3_3_1_dnl_model_error_and_force_law(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(3.25)", {"3.25"},
                         "closed-loop error of the DNL law with model error (free motion)");
    e.printed_text = "ë + Kv ė + Kp e = J Â^-1 [(A - Â) J^-1 θ̈ + H - Ĥ]";
    e.corrected_text =
        "ë + Kv ė + Kp e = J Â^-1 [(A - Â) θ̈ + H - Ĥ] (J^-1 applied to a joint acceleration is "
        "dimensionally wrong)";
    e.consequence =
        "none at rest (the term vanishes with θ̈, so (3.26) is unaffected); the library's analysis "
        "uses the corrected form";
    e.failure_class = FailureClass::typo;
    e.accept = planar_regular;
    auto run = [](const AuditContext& c, const AuditState& s, int which) {
      const Planar m = planar(c, s);
      const Reference r = reference_of(m, s);
      const double x = model_error(s);
      const Vector3d u = r.Xd_ddot + r.Kv * (r.Xd_dot - m.Xdot) + r.Kp * (r.Xd - m.X);
      const Matrix3d A_hat = (1 + x) * m.A;
      const Vector3d H_hat = (1 + x) * m.H();
      const Vector3d qdd =
          plant(m, A_hat * m.J.inverse() * (u - m.Jdot * m.qd) + H_hat, Vector3d::Zero());
      if (which == 0) {
        const Vector3d e_ddot = r.Xd_ddot - (m.J * qdd + m.Jdot * m.qd);
        return VectorXd(e_ddot + r.Kv * (r.Xd_dot - m.Xdot) + r.Kp * (r.Xd - m.X));
      }
      const Vector3d joint = which == 1 ? Vector3d(m.J.inverse() * qdd) : qdd;
      return VectorXd(m.J * A_hat.inverse() * ((m.A - A_hat) * joint + m.H() - H_hat));
    };
    e.printed = [run](const AuditContext& c, const AuditState& s) { return run(c, s, 1); };
    e.corrected = [run](const AuditContext& c, const AuditState& s) { return run(c, s, 2); };
    e.reference = [run](const AuditContext& c, const AuditState& s) { return run(c, s, 0); };
    e.tolerance = 1e-8;
    e.tests = {"HybridControl.DnlSteadyStateErrorUnderModelErrorMatches326"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(3.26)", {"3.26"},
                         "steady-state DNL error under model error (at rest, constant reference)");
    e.printed_text = "e_x,p = Kp^-1 J Â^-1 [(A - Â) J^-1 θ̈ + H - Ĥ]";
    e.notation_note =
        "inherits the J^-1 θ̈ of (3.25), which vanishes at rest; at rest H - Ĥ = g - ĝ";
    e.accept = planar_regular;
    auto state = [](const AuditContext& c, AuditState s) {
      s.qd.setZero();
      return planar(c, s);
    };
    e.printed = [state](const AuditContext& c, const AuditState& s) {
      const Planar m = state(c, s);
      const Reference r = reference_of(m, s);
      const double x = model_error(s);
      const Vector3d qdd = Vector3d::Zero();
      return VectorXd(r.Kp.inverse() * m.J * ((1 + x) * m.A).inverse() *
                      ((m.A - (1 + x) * m.A) * m.J.inverse() * qdd + m.g - (1 + x) * m.g));
    };
    e.reference = [state](const AuditContext& c, const AuditState& s) {
      // The error e for which the DNL law holds the model at rest: Â J^-1 Kp e + ĝ = g.
      const Planar m = state(c, s);
      const Reference r = reference_of(m, s);
      const double x = model_error(s);
      return VectorXd(
          ((1 + x) * m.A * m.J.inverse() * r.Kp).fullPivLu().solve(m.g - (1 + x) * m.g));
    };
    e.tolerance = 1e-9;
    e.tests = {"HybridControl.DnlSteadyStateErrorUnderModelErrorMatches326"};
    out.push_back(e);
  }
  out.push_back(definition(
      "(3.27)", {"3.27"}, "gain rule Kp,ii ≥ |f_i,max| / |e_imp,i|",
      "a design inequality: with a diagonal Kp it restates |e_i| = |f_i| / Kp,ii of (3.26)"));
  {
    AuditEntry e = entry("(3.28)", {"3.28"}, "PID force law through the force-controlled rows");
    e.printed_text = "Γ_F = [(I - S) J]^T [F^d + Kf (F^d - F) - Kfv Ẋ + Kfp ∫(F^d - F) dτ]";
    e.notation_note =
        "the bracket mixes the scalar force terms with the vector Ẋ; (I - S) keeps only its normal "
        "row, so it reads "
        "J_n^T (F^d + Kf (F^d - F) - Kfv ẋ_n + Kfi ∫(F^d - F)); Kfp is the integral gain called "
        "Kfi in §3.3.4";
    e.accept = planar_regular;
    auto terms = [](const AuditState& s) {
      return Eigen::Vector4d(10 + 5 * s.x(0), 10 + 5 * s.x(1), 0.1 * s.x(2), 100);
    };
    e.printed = [terms](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Eigen::Vector4d t = terms(s);  // F^d, F, ∫, Kf
      Matrix3d S = Matrix3d::Identity();
      S(1, 1) = 0;
      Vector3d b = Vector3d::Constant(t(0) + t(3) * (t(0) - t(1)) + 100 * t(2)) - 500 * m.Xdot;
      return VectorXd(((Matrix3d::Identity() - S) * m.J).transpose() * b);
    };
    e.reference = [terms](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Eigen::Vector4d t = terms(s);
      const Eigen::RowVector3d Jn = m.J.row(1);
      return VectorXd(Jn.transpose() *
                      (t(0) + t(3) * (t(0) - t(1)) - 500 * m.Xdot(1) + 100 * t(2)));
    };
    e.tests = {"HybridControl.ForceConvergesToTheDesiredForceDnl"};
    out.push_back(e);
  }
  out.push_back(
      definition("(3.29)", {"3.29"}, "Γ = Γ_p + Γ_F", "definition of the applied torque"));
}

// Thesis §3.3.3.1, the planar compliance frame: coordinates, rates and Jacobian, (3.30)-(3.36).
void add_section_3_3_3_1_planar_compliance_frame(std::vector<AuditEntry>& out) {
  auto Rc = [](double b) {
    Matrix3d R;
    R << -std::sin(b), -std::cos(b), 0, std::cos(b), -std::sin(b), 0, 0, 0, 1;
    return R;
  };
  {
    AuditEntry e = entry("(3.30)-(3.31)", {"3.30", "3.31"}, "planar compliance-frame coordinates");
    e.printed_text =
        "cX_E = [[-s cβ0, -c cβ0, 0], [c cβ0, -s cβ0, 0], [0, 0, 1]] 0X_E + (0, 0, cβ0), X = (x, "
        "z, β)";
    e.notation_note =
        "the matrix is a rotation (by cβ0 + π/2; its rows are x_c, z_c in frame 0), the angle "
        "offset cβ0 cancels "
        "in every error; the figure fixing cβ0 is missing from the extracted text";
    e.printed = [Rc](const AuditContext&, const AuditState& s) {
      const Matrix3d R = Rc(kPi * s.x(0));
      return join({flat(Matrix3d(R.transpose() * R)), scalar(R.determinant())});
    };
    e.reference = [](const AuditContext&, const AuditState&) {
      return join({flat(Matrix3d::Identity()), scalar(1)});
    };
    e.tests = {"HybridControl.DnlExactModelErrorFollowsTheSecondOrderEquation"};
    out.push_back(e);
  }
  {
    AuditEntry e =
        entry("(3.32)", {"3.32"}, "rate of the compliance coordinates with a turning frame");
    e.printed_text = "cẊ = R(cβ0) 0Ẋ + cβ̇0 [[-c, s, 0], [-s, -c, 0], [0, 0, 0]] 0X + (0, 0, cβ̇0)";
    e.accept = planar_regular;
    auto cX = [Rc](const Planar& m, const AuditState& s, double t) {
      const double b = kPi * s.x(0) + t * s.x(1);
      const Vector3d X = planar_forward_kinematics(m.p, m.q + t * m.qd);
      return VectorXd(Rc(b) * X + Vector3d(0, 0, b));
    };
    e.printed = [Rc](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const double b = kPi * s.x(0), bd = s.x(1);
      Matrix3d D;
      D << -std::cos(b) * bd, std::sin(b) * bd, 0, -std::sin(b) * bd, -std::cos(b) * bd, 0, 0, 0, 0;
      return VectorXd(Rc(b) * m.Xdot + D * m.X + Vector3d(0, 0, bd));
    };
    e.reference = [cX](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      return fd1([&](double t) { return cX(m, s, t); });
    };
    e.tolerance = 1e-8;
    e.tests = {"HybridControl.DnlExactModelErrorFollowsTheSecondOrderEquation"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(3.33)-(3.35)", {"3.33", "3.34", "3.35"},
                         "compliance-frame rates and J_c = R J (constant frame)");
    e.printed_text = "cẊ = R(cβ0) 0Ẋ = R(cβ0) J θ̇ = J_c θ̇, J_c = R(cβ0) J";
    e.accept = planar_regular;
    e.printed = [Rc](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      return VectorXd(Rc(kPi * s.x(0)) * m.J * m.qd);
    };
    e.reference = [Rc](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      return fd1([&](double t) {
        return VectorXd(Rc(kPi * s.x(0)) * planar_forward_kinematics(m.p, m.q + t * m.qd));
      });
    };
    e.tolerance = 1e-8;
    e.tests = {"PlanarJacobian.EqualsFiniteDifferencesOfPlanarForwardKinematics"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(3.36)-(3.37)", {"3.36", "3.37"},
                         "compliance-frame accelerations, J̇_c = R J̇ (constant frame)");
    e.printed_text = "cẌ = J_c θ̈ + J̇_c θ̇, J̇_c = R(cβ0) J̇";
    e.accept = planar_regular;
    e.printed = [Rc](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Matrix3d R = Rc(kPi * s.x(0));
      return VectorXd(R * m.J * planar_joints_of(s.qdd) + R * m.Jdot * m.qd);
    };
    e.reference = [Rc](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Vector3d qdd = planar_joints_of(s.qdd);
      return fd2([&](double t) {
        return VectorXd(Rc(kPi * s.x(0)) *
                        planar_forward_kinematics(m.p, m.q + t * m.qd + 0.5 * t * t * qdd));
      });
    };
    e.tolerance = 1e-5;
    e.tests = {"PlanarJacobian.DerivativeEqualsFiniteDifferenceAlongThePathAndTheSixDofDerivative"};
    out.push_back(e);
  }
}

// Thesis §3.3.3.1, the entries of J̇ printed after (3.37).
void add_section_3_3_3_1_printed_jacobian_derivative(std::vector<AuditEntry>& out) {
  // The printed J̇ entries after (3.37).
  auto printed_Jdot = [](const PlanarParameters& p, const PlanarJoints& q, const PlanarJoints& qd,
                         bool fix22, bool fix_tool) {
    const double c2 = std::cos(q(0)), s2 = std::sin(q(0)), c3 = std::cos(q(1)), s3 = std::sin(q(1));
    const double c23 = std::cos(q(0) + q(1)), s23 = std::sin(q(0) + q(1)), c235 = std::cos(q.sum()),
                 s235 = std::sin(q.sum());
    const double t2 = qd(0), t23 = qd(0) + qd(1), t235 = qd.sum(), a2 = p.a2_m, a3 = p.a3_m,
                 d4 = p.d4_m, l6 = p.tool_length_m;
    const double tool1 = fix_tool ? s235 : c235, tool2 = fix_tool ? c235 : s235;  // rows 1 and 2
    (void)c3;
    Matrix3d J;
    J(0, 0) = -(a2 * c2 * t2 + a3 * c23 * t23 + d4 * s23 * t23 + l6 * tool1 * t235);
    J(0, 1) = -(a3 * c23 * t23 + d4 * s23 * t23 + l6 * tool1 * t235);
    J(0, 2) = -l6 * tool1 * t235;
    J(1, 0) = a2 * s2 * t2 + a3 * s23 * t23 - d4 * c23 * t23 - l6 * tool2 * t235;
    J(1, 1) = a3 * (fix22 ? s23 : s3) * t23 - d4 * c23 * t23 - l6 * tool2 * t235;
    J(1, 2) = -l6 * tool2 * t235;
    J.row(2).setZero();
    return J;
  };
  auto Jdot_fd = [](const AuditContext& c, const AuditState& s) {
    const Planar m = planar(c, s);
    return fd1([&](double t) { return flat(planar_jacobian(m.p, m.q + t * m.qd)); });
  };
  {
    AuditEntry e = entry("(3.37) J̇22", {"3.37"}, "entry (2,2) of the printed J̇ (wrist, l6 = 0)");
    e.printed_text = "J̇22 = a3 s3 (θ̇2 + θ̇3) - d4 c23 (θ̇2 + θ̇3) - l6 s235 (θ̇2 + θ̇3 + θ̇5)";
    e.corrected_text = "J̇22 = a3 s23 (θ̇2 + θ̇3) - d4 c23 (θ̇2 + θ̇3) + tool term (as J̇21 and (D.16))";
    e.consequence =
        "as printed J̇ q̇ of the DNL law (3.18) is wrong in the z row; the library differentiates "
        "(D.12)";
    e.failure_class = FailureClass::typo;
    e.adjust = [](AuditState& s) { s.l6 = 0; };
    e.printed = [printed_Jdot](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      return flat(printed_Jdot(m.p, m.q, m.qd, false, false));
    };
    e.corrected = [printed_Jdot](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      return flat(printed_Jdot(m.p, m.q, m.qd, true, false));
    };
    e.reference = Jdot_fd;
    e.tolerance = 1e-8;
    e.tests = {"PlanarJacobian.PrintedEq337DerivativeIsWrongWithATool"};
    out.push_back(e);
  }
  {
    AuditEntry e =
        entry("(3.37) tool terms", {"3.37"}, "tool terms of the printed J̇ (l6 > 0, J̇22 corrected)");
    e.printed_text = "rows 1 and 2 of J̇ carry -l6 c235 θ̇235 and -l6 s235 θ̇235";
    e.corrected_text =
        "-l6 s235 θ̇235 (row 1) and -l6 c235 θ̇235 (row 2): the derivative of the tool along z6 = "
        "(s235, 0, c235) "
        "of (D.1) and (1.13); the printed terms belong to a tool along (c235, 0, s235)";
    e.consequence =
        "with a tool (the scenarios use l6 = 0.1 m) J̇ q̇ of the DNL law is wrong by O(l6 φ̇²) in the "
        "x and z rows; "
        "the library uses the derivative of its planar Jacobian";
    e.failure_class = FailureClass::substantive;
    e.printed = [printed_Jdot](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      return flat(printed_Jdot(m.p, m.q, m.qd, true, false));
    };
    e.corrected = [printed_Jdot](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      return flat(printed_Jdot(m.p, m.q, m.qd, true, true));
    };
    e.reference = Jdot_fd;
    e.tolerance = 1e-8;
    e.tests = {"PlanarJacobian.PrintedEq337DerivativeIsWrongWithATool"};
    out.push_back(e);
  }
}

// The passive (Slotine-Li) law in joint space, (3.38)-(3.50): the desired joint motion read
// from x.
struct JointRef {
  Vector3d qd_des, qd_dot, qd_ddot;
};
JointRef joint_ref(const Planar& m, const AuditState& s) {
  return JointRef{m.q + 0.1 * s.x.segment<3>(0), 0.5 * s.x.segment<3>(3), 2 * s.x.segment<3>(6)};
}

// Thesis §3.3.3.2, the passive (Slotine-Li) law in joint space on the planar model: the law, its
// reference velocity, closed loop and Lyapunov function, (3.38)-(3.46).
void add_section_3_3_3_2_passive_law(std::vector<AuditEntry>& out) {
  out.push_back(definition("(3.38)", {"3.38"}, "passive law Γ = A v̇ + C v + g - K_D (θ̇ - v)",
                           "definition of the law; its closed loop is audited in (3.43)-(3.45)"));
  {
    AuditEntry e = entry("(3.39)", {"3.39"}, "the robot's dynamics without contact (planar model)");
    e.printed_text = "Γ = A(θ) θ̈ + C(θ, θ̇) θ̇ + g(θ)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      return VectorXd(m.A * planar_joints_of(s.qdd) + m.C * m.qd + m.g);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return VectorXd(planar_inverse_dynamics(c.planar_with_tool(s.l6), planar_joints_of(s.q),
                                              planar_joints_of(s.qd), planar_joints_of(s.qdd)));
    };
    e.tests = {"PlanarDynamics.InverseDynamicsEqualsRows235OfNewtonEulerWithFrictionAndToolWrench"};
    out.push_back(e);
  }
  out.push_back(definition("(3.40)", {"3.40"}, "reference velocity v = θ̇^d - Λ (θ - θ^d)",
                           "definition; note e = θ - θ^d here, the opposite sign of (3.22)"));
  {
    AuditEntry e = entry("(3.41)-(3.42)", {"3.41", "3.42"}, "v̇ and the sliding variable r");
    e.printed_text = "v̇ = θ̈^d - Λ (θ̇ - θ̇^d);  r = θ̇ - v = ė + Λ e";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Reference g = reference_of(m, s);
      const JointRef r = joint_ref(m, s);
      const Vector3d e_ = m.q - r.qd_des, e_dot = m.qd - r.qd_dot;
      return join({VectorXd(r.qd_ddot - g.Lambda * e_dot), VectorXd(e_dot + g.Lambda * e_)});
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Reference g = reference_of(m, s);
      const JointRef r = joint_ref(m, s);
      auto v = [&](double t) {
        const Vector3d th = m.q + t * m.qd, thd = r.qd_des + t * r.qd_dot + 0.5 * t * t * r.qd_ddot,
                       thd_dot = r.qd_dot + t * r.qd_ddot;
        return VectorXd(thd_dot - g.Lambda * (th - thd));
      };
      return join({fd1(v), VectorXd(m.qd - v(0))});
    };
    e.tolerance = 1e-7;
    e.tests = {"HybridControl.PassiveExactModelLyapunovDerivativeIsMinusRKr"};
    out.push_back(e);
  }
  // Closed loop of (3.38) on the model: returns q_ddot, v, v_dot, r.
  struct PassiveLoop {
    Vector3d qdd, v, v_dot, r;
  };
  auto passive_loop = [](const Planar& m, const Reference& g, const AuditState& s) {
    const JointRef rf = joint_ref(m, s);
    PassiveLoop L;
    L.v = rf.qd_dot - g.Lambda * (m.q - rf.qd_des);
    L.v_dot = rf.qd_ddot - g.Lambda * (m.qd - rf.qd_dot);
    const Vector3d tau = m.A * L.v_dot + m.C * L.v + m.g - g.KD * (m.qd - L.v);
    L.qdd = plant(m, tau, Vector3d::Zero());
    L.r = m.qd - L.v;
    return L;
  };
  {
    AuditEntry e = entry("(3.43)", {"3.43"}, "closed loop of the passive law (exact model)");
    e.printed_text = "A ṙ + C r + K_D r = 0";
    e.printed = [passive_loop](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Reference g = reference_of(m, s);
      const PassiveLoop L = passive_loop(m, g, s);
      return VectorXd(m.A * (L.qdd - L.v_dot) + m.C * L.r + g.KD * L.r);
    };
    e.reference = [](const AuditContext&, const AuditState&) { return VectorXd(Vector3d::Zero()); };
    e.tolerance = 1e-9;
    e.tests = {"HybridControl.PassiveExactModelLyapunovDerivativeIsMinusRKr"};
    out.push_back(e);
  }
  out.push_back(definition("(3.44)", {"3.44"}, "Lyapunov function V = ½ rᵀ A r",
                           "definition; its derivative is audited in (3.45)"));
  {
    AuditEntry e = entry("(3.45)", {"3.45"},
                         "derivative of V along the closed loop (Christoffel-consistent C)");
    e.printed_text = "V̇ = rᵀ A ṙ + ½ rᵀ Ȧ r = -rᵀ K_D r + ½ rᵀ (Ȧ - 2C) r";
    e.reading_note =
        "(Ȧ - 2C) is skew for the Christoffel C the library uses, so the last term is zero and V̇ = "
        "-rᵀ K_D r";
    e.printed = [passive_loop](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Reference g = reference_of(m, s);
      const PassiveLoop L = passive_loop(m, g, s);
      const PlanarDynamicParameters dp = c.planar_with_tool(s.l6);
      const Matrix3d A_dot = Eigen::Map<const Matrix3d>(
          fd1([&](double t) {
            return flat(planar_dynamic_terms(dp, m.q + t * m.qd, m.qd).A);
          }).data());
      const Vector3d r_dot = L.qdd - L.v_dot;
      const double line1 = L.r.dot(m.A * r_dot) + 0.5 * L.r.dot(A_dot * L.r);
      const double line2 = -L.r.dot(g.KD * L.r) + 0.5 * L.r.dot((A_dot - 2 * m.C) * L.r);
      return VectorXd(Vector3d(line1, line2, -L.r.dot(g.KD * L.r)));
    };
    e.reference = [passive_loop](const AuditContext& c, const AuditState& s) {
      // V(t) = ½ r(t)ᵀ A(q(t)) r(t) along the closed loop, by finite differences.
      const Planar m = planar(c, s);
      const Reference g = reference_of(m, s);
      const PassiveLoop L = passive_loop(m, g, s);
      const PlanarDynamicParameters dp = c.planar_with_tool(s.l6);
      const Vector3d r_dot = L.qdd - L.v_dot;
      const VectorXd Vdot = fd1([&](double t) {
        const Vector3d r = L.r + t * r_dot;
        return scalar(0.5 * r.dot(planar_dynamic_terms(dp, m.q + t * m.qd, m.qd).A * r));
      });
      return VectorXd(Vector3d::Constant(Vdot(0)));
    };
    e.tolerance = 1e-7;
    e.tests = {"HybridControl.PassiveExactModelLyapunovDerivativeIsMinusRKr",
               "PlanarDynamics.InertiaDerivativeMinusTwiceCIsSkewSymmetric"};
    out.push_back(e);
  }
  out.push_back(definition("(3.46)", {"3.46"}, "ė + Λ e = 0 once r = 0",
                           "consequence of (3.42) with r = 0; no further numeric content"));
}

// Thesis §3.3.3.2, the passive law with the estimates Â, Ĉ, ĝ: its closed loop and steady-state
// error, (3.47)-(3.49).
void add_section_3_3_3_2_passive_law_with_model_error(std::vector<AuditEntry>& out) {
  out.push_back(definition("(3.47)", {"3.47"}, "passive law with the estimates Â, Ĉ, ĝ",
                           "definition; its closed loop is audited in (3.48)-(3.49)"));
  {
    AuditEntry e = entry("(3.48)", {"3.48"}, "closed loop of the passive law with model error");
    e.printed_text = "-Â ë - (Â Λ + Ĉ + K_D) ė - (Ĉ + K_D) Λ e = (A - Â) θ̈ + (C - Ĉ) θ̇ + (g - ĝ)";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Reference g = reference_of(m, s);
      const JointRef rf = joint_ref(m, s);
      const double x = model_error(s);
      const Vector3d v = rf.qd_dot - g.Lambda * (m.q - rf.qd_des),
                     v_dot = rf.qd_ddot - g.Lambda * (m.qd - rf.qd_dot);
      const Vector3d tau = (1 + x) * (m.A * v_dot + m.C * v + m.g) - g.KD * (m.qd - v);
      const Vector3d qdd = plant(m, tau, Vector3d::Zero());
      const Vector3d e_ = m.q - rf.qd_des, e_dot = m.qd - rf.qd_dot, e_ddot = qdd - rf.qd_ddot;
      const Matrix3d Ah = (1 + x) * m.A, Ch = (1 + x) * m.C;
      return VectorXd(-Ah * e_ddot - (Ah * g.Lambda + Ch + g.KD) * e_dot -
                      (Ch + g.KD) * g.Lambda * e_ -
                      ((m.A - Ah) * qdd + (m.C - Ch) * m.qd + (m.g - (1 + x) * m.g)));
    };
    e.reference = [](const AuditContext&, const AuditState&) { return VectorXd(Vector3d::Zero()); };
    e.tolerance = 1e-8;
    e.tests = {"HybridControl.PassiveSteadyStateErrorUnderModelErrorMatches349"};
    out.push_back(e);
  }
  {
    AuditEntry e =
        entry("(3.49)", {"3.49"},
              "steady-state passive error under model error (at rest, constant reference)");
    e.printed_text = "e_p = -[(Ĉ + K_D) Λ]^-1 [(A - Â) θ̈ + (C - Ĉ) θ̇ + (g - ĝ)]";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      AuditState r = s;
      r.qd.setZero();
      const Planar m = planar(c, r);
      const Reference g = reference_of(m, r);
      const double x = model_error(s);
      return VectorXd(-((1 + x) * m.C + g.KD).operator*(g.Lambda).inverse() *
                      (m.g - (1 + x) * m.g));
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      // e = θ - θ^d holding the model at rest under (3.47) with a constant reference: ĝ + K_D Λ
      // e... solved directly.
      AuditState r = s;
      r.qd.setZero();
      const Planar m = planar(c, r);
      const Reference g = reference_of(m, r);
      const double x = model_error(s);
      // at rest v = -Λ e, v̇ = 0, Ĉ(θ, 0) = 0: Γ = ĝ + K_D v = g  =>  -K_D Λ e = g - ĝ
      return VectorXd((-g.KD * g.Lambda).fullPivLu().solve(m.g - (1 + x) * m.g));
    };
    e.tolerance = 1e-9;
    e.tests = {"HybridControl.PassiveSteadyStateErrorUnderModelErrorMatches349"};
    out.push_back(e);
  }
}

// Thesis §3.3.3.2, the passive/PID hybrid law in contact, (3.50)-(3.53).
void add_section_3_3_3_2_passive_law_in_contact(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(3.50)", {"3.50"}, "the robot's dynamics in contact (planar model)");
    e.printed_text = "Γ = A θ̈ + C θ̇ + g + J^T F";
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const Planar m = planar(c, s);
      const Vector3d F = 20 * s.x.segment<3>(12);
      return VectorXd(m.A * planar_joints_of(s.qdd) + m.C * m.qd + m.g + m.J.transpose() * F);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      return VectorXd(planar_inverse_dynamics(c.planar_with_tool(s.l6), planar_joints_of(s.q),
                                              planar_joints_of(s.qd), planar_joints_of(s.qdd),
                                              20 * s.x.segment<3>(12)));
    };
    e.tests = {"PlanarDynamics.InverseDynamicsEqualsRows235OfNewtonEulerWithFrictionAndToolWrench"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(3.51)-(3.53)", {"3.51", "3.52", "3.53"},
                         "passive law in task space: its closed loop must be A ṙ + C r + K_D r = 0 "
                         "(residual relative to the torque terms)");
    e.printed_text =
        "v̇x = J^-1 cẊ^d - Λ J^-1 (cX - cX^d);  v̇x = J^-1 (cẌ^d - J̇ J^-1 cẊ^d) - Λ J^-1 (cẊ - "
        "cẊ^d);  "
        "Γ_p = A [S J_c]^+ v̇x + C [S J_c]^+ vx - K_D [S J_c]^+ (cẊ - vx) + g";
    e.corrected_text =
        "vx = S (Ẋ^d - Λ (X - X^d)) (Cartesian), q̇_r = (S J_c)^+ vx, q̈_r = d/dt q̇_r, "
        "Γ_p = A q̈_r + C q̇_r + g - K_D (q̇ - q̇_r) (SPEC.md; proofs/hybrid_control.md §4)";
    e.consequence =
        "(3.51) labels the velocity v̇x and maps it to joint space with J^-1 (Λ then acts in joint "
        "space, ignoring S); "
        "(3.52) is not the derivative of (3.51); (3.53) applies [S J_c]^+ to joint quantities and "
        "subtracts a joint "
        "quantity from cẊ. The closed loop is not A ṙ + C r + K_D r = 0, so (3.45) does not apply. "
        "lib/puma560/control "
        "implements the corrected law";
    e.reading_note =
        "audited in free motion (S = I, compliance frame = frame 0) with a diagonal, non-isotropic "
        "Λ as in the 3-D "
        "experiments; vx of (3.51) is read as the velocity";
    e.failure_class = FailureClass::substantive;
    e.accept = planar_regular;
    // Residual A ṙ + C r + K_D r of the closed loop, r = q̇ - q̇_r with the consistent q̇_r, q̈_r by
    // finite differences of q̇_r along the motion.
    auto residual = [](const AuditContext& c, const AuditState& s, bool fixed) {
      const Planar m = planar(c, s);
      const Reference g = reference_of(m, s);
      auto qr_dot = [&](double t, const Vector3d& qdd) {
        const Vector3d q = m.q + t * m.qd + 0.5 * t * t * qdd, qd = m.qd + t * qdd;
        const Vector3d X = planar_forward_kinematics(m.p, q),
                       Xd = g.Xd + t * g.Xd_dot + 0.5 * t * t * g.Xd_ddot,
                       Xd_dot = g.Xd_dot + t * g.Xd_ddot;
        (void)qd;
        return Vector3d(planar_jacobian(m.p, q).inverse() * (Xd_dot - g.Lambda * (X - Xd)));
      };
      Vector3d tau;
      if (fixed) {
        const Vector3d qr = qr_dot(0, Vector3d::Zero());
        const Vector3d qrdd =
            m.J.inverse() * (g.Xd_ddot - g.Lambda * (m.Xdot - g.Xd_dot) - m.Jdot * qr);
        tau = m.A * qrdd + m.C * qr + m.g - g.KD * (m.qd - qr);
      } else {
        const Matrix3d Ji = m.J.inverse();
        const Vector3d vx = Ji * g.Xd_dot - g.Lambda * Ji * (m.X - g.Xd);
        const Vector3d vx_dot =
            Ji * (g.Xd_ddot - m.Jdot * Ji * g.Xd_dot) - g.Lambda * Ji * (m.Xdot - g.Xd_dot);
        tau = m.A * Ji * vx_dot + m.C * Ji * vx - g.KD * Ji * (m.Xdot - vx) + m.g;
      }
      const Vector3d qdd = plant(m, tau, Vector3d::Zero());
      const Vector3d qr = qr_dot(0, qdd);
      // Richardson-extrapolated central difference (O(h^4)): q̇_r changes fast near the elbow
      // singularity.
      auto f = [&](double t) { return VectorXd(qr_dot(t, qdd)); };
      const Vector3d qrdd = (4 * fd1(f, 0.5e-4) - fd1(f, 1e-4)) / 3;
      const Vector3d r = m.qd - qr;
      // relative to the size of the terms (q̈_r by finite differences carries their rounding)
      const double scale =
          std::max({1.0, (m.A * qrdd).cwiseAbs().maxCoeff(), (m.A * qdd).cwiseAbs().maxCoeff(),
                    (g.KD * r).cwiseAbs().maxCoeff()});
      return VectorXd((m.A * (qdd - qrdd) + m.C * r + g.KD * r) / scale);
    };
    e.printed = [residual](const AuditContext& c, const AuditState& s) {
      return residual(c, s, false);
    };
    e.corrected = [residual](const AuditContext& c, const AuditState& s) {
      return residual(c, s, true);
    };
    e.reference = [](const AuditContext&, const AuditState&) { return VectorXd(Vector3d::Zero()); };
    e.tolerance = 1e-5;  // relative to the largest torque term (finite-difference q̈_r: about 2e-6)
    e.accept = [](const AuditContext& c, const AuditState& s) {
      return std::abs(planar_jacobian_determinant(planar_parameters(c.kinematics(s.l6)),
                                                  planar_joints_of(s.q))) > 0.03;
    };
    e.tests = {"HybridControl.PassiveExactModelLyapunovDerivativeIsMinusRKr",
               "HybridControl.PassiveReferenceAccelerationIsTheDerivativeOfTheReferenceVelocity"};
    out.push_back(e);
  }
}

// Thesis §3.4.2.1, the path of the 3-D task on the sphere, (3.54)-(3.55).
void add_section_3_4_2_1_sphere_path(std::vector<AuditEntry>& out) {
  {
    AuditEntry e =
        entry("(3.54)", {"3.54"}, "tool position on the sphere in spherical coordinates");
    e.printed_text = "0xE = ρ sin u cos v, 0yE = ρ sin u sin v, 0zE = ρ cos u";
    e.corrected_text =
        "p = c + ρ (sin u cos v, sin u sin v, cos u), c the sphere's centre (given in §3.4.1)";
    e.consequence =
        "as printed the path is on a sphere centred at the base origin, not on the environment; "
        "lib/puma560/trajectory adds the centre";
    e.failure_class = FailureClass::typo;
    auto point = [](const AuditState& s, bool fixed) {
      const Vector3d centre(in(s.x(0), 0.3, 0.6), in(s.x(1), 0.3, 0.7), in(s.x(2), 0.0, 0.4));
      const double rho = in(s.x(3), 0.1, 0.2), u = in(s.x(4), 0.2, 2.9), v = kPi * s.x(5);
      const Vector3d p =
          rho * Vector3d(std::sin(u) * std::cos(v), std::sin(u) * std::sin(v), std::cos(u)) +
          (fixed ? centre : Vector3d::Zero());
      // distance to the sphere's surface and the direction from its centre against (u, v)
      const Vector3d n = (p - centre).normalized();
      return VectorXd(Eigen::Vector3d((p - centre).norm() - rho,
                                      std::acos(std::clamp(n.z(), -1.0, 1.0)) - u,
                                      wrap(std::atan2(n.y(), n.x()) - v)));
    };
    e.printed = [point](const AuditContext&, const AuditState& s) { return point(s, false); };
    e.corrected = [point](const AuditContext&, const AuditState& s) { return point(s, true); };
    e.reference = [](const AuditContext&, const AuditState&) { return VectorXd(Vector3d::Zero()); };
    e.tests = {"TrajectorySphereTask.ContactPathLiesOnTheSphereWithTheToolAlongTheInwardNormal"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(3.55)", {"3.55"},
                         "tool orientation on the sphere: the tool axis along the inward normal");
    e.printed_text = "α = v, β = u + π, γ = v";
    e.notation_note =
        "β = u + π lies outside the canonical range (0, π); the canonical triple of the same "
        "rotation is (v + π, π - u, v + π)";
    e.printed = [](const AuditContext&, const AuditState& s) {
      const double u = in(s.x(4), 0.2, 2.9), v = kPi * s.x(5);
      return VectorXd(rotation_zyz(v, u + kPi, v).col(2));
    };
    e.reference = [](const AuditContext&, const AuditState& s) {
      const double u = in(s.x(4), 0.2, 2.9), v = kPi * s.x(5);
      return VectorXd(-Vector3d(std::sin(u) * std::cos(v), std::sin(u) * std::sin(v), std::cos(u)));
    };
    e.tests = {"TrajectorySphereTask.Eq355EulerAnglesAreTheCanonicalTriple"};
    out.push_back(e);
  }
}

// Thesis §3.4.3.1, the 3-D compliance frame: pose, twist and Euler rates, (3.56)-(3.61).
void add_section_3_4_3_1_compliance_frame_pose_and_rates(std::vector<AuditEntry>& out) {
  out.push_back(
      definition("(3.56)-(3.57)", {"3.56", "3.57"},
                 "compliance-frame pose (R_c0 p, Euler(R_c0 R_0E)) and twist diag(R_c0, R_c0) V",
                 "definitions of the projected pose and twist; with c = E the orientation part is "
                 "constant (the "
                 "thesis' own « Problème », which leads to Fig. 3.20')"));
  {
    AuditEntry e =
        entry("(3.58)-(3.59)", {"3.58", "3.59"}, "Euler rates from the twist and back, frame 0");
    e.printed_text = "0Ẋ = diag(I3, 0E^-1) 0V_E;  0V_E = diag(I3, 0E) 0Ẋ";
    e.accept = spatial_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Vector3d e0 = euler_zyz_printed(forward_kinematics_dh(k, s.q).rotation());
      const Matrix3d E = euler_rate_matrix_printed(e0(0), e0(1));
      const Vec6 V = geometric_jacobian(k, s.q) * s.qd;
      const VectorXd Xd = fd1_angles([&](double t) {
        const Pose X = forward_kinematics_dh(k, s.q + t * s.qd);
        return join({VectorXd(X.translation()), VectorXd(euler_zyz_printed(X.rotation()))});
      });
      return join({VectorXd(V.head<3>()), VectorXd(E.inverse() * V.tail<3>()), VectorXd(Xd.head(3)),
                   VectorXd(E * Xd.tail(3))});
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Vec6 V = geometric_jacobian(k, s.q) * s.qd;
      const VectorXd Xd = fd1_angles([&](double t) {
        const Pose X = forward_kinematics_dh(k, s.q + t * s.qd);
        return join({VectorXd(X.translation()), VectorXd(euler_zyz_printed(X.rotation()))});
      });
      return join({Xd, VectorXd(V)});
    };
    e.tolerance = 1e-7;
    e.tests = {"EulerZyz.RateMatrixMapsAngleRatesToAngularVelocity"};
    out.push_back(e);
  }
  // (3.60)-(3.61) with a compliance frame that is constant (3.60) or turns (3.61).
  for (int moving = 0; moving < 2; ++moving) {
    AuditEntry e =
        entry(moving ? "(3.61)" : "(3.60)", {moving ? "3.61" : "3.60"},
              moving ? "rates of the compliance-frame pose (3.56) for a turning frame (c = E^d on "
                       "the sphere)"
                     : "Euler rates of the compliance-frame orientation (constant frame)");
    e.printed_text = moving ? "cẊ = diag(cR0, cE^-1 cR0 0E) 0Ẋ" : "cẊ = diag(I3, cE^-1) cV_E";
    if (moving) {
      e.corrected_text =
          "cẊ = diag(cR0, cE^-1 cR0 0E) 0Ẋ + (ċR0 0p, -cE^-1 cR0 ω_c): the derivative of (3.56) "
          "also has the rate of "
          "cR0 (ω_c the angular velocity of frame c)";
      e.consequence =
          "for the sphere task (c = E^d, turning) the printed rates are not the derivative of "
          "(3.56), and ċR0 0p depends "
          "on where frame 0 is; lib/puma560/control rotates each base-frame error instead (Pe, "
          "Pė), which "
          "is origin-free "
          "(proofs/hybrid_control.md §2)";
      e.failure_class = FailureClass::substantive;
    } else {
      e.notation_note =
          "holds for a compliance frame fixed in frame 0 (cV_E = diag(cR0, cR0) 0V_E of (3.57)); "
          "see (3.61) for a turning frame";
    }
    e.accept = compliance_regular;
    auto rates = [moving](const AuditContext& c, const AuditState& s, bool fixed) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Compliance cf = compliance(s, moving == 1);
      const Matrix3d R_c0 = cf.R_c0(0);
      const Pose X = forward_kinematics_dh(k, s.q);
      const Vec6 V = geometric_jacobian(k, s.q) * s.qd;
      const Vector3d ec = euler_zyz_printed(R_c0 * X.rotation());
      const Matrix3d Ec = euler_rate_matrix_printed(ec(0), ec(1));
      if (!moving)
        return join({VectorXd(R_c0 * V.head<3>()), VectorXd(Ec.inverse() * (R_c0 * V.tail<3>()))});
      const Vec6 Xd0 = analytic_J(k, s.q) * s.qd;
      const Mat6 P = printed_P(k, s.q, R_c0);
      Vec6 out = P * Xd0;
      if (fixed) {
        const Matrix3d R_c0_dot = -R_c0 * skew(cf.w_c);
        out.head<3>() += R_c0_dot * X.translation();
        out.tail<3>() -= Ec.inverse() * R_c0 * cf.w_c;
      }
      return VectorXd(out);
    };
    e.printed = [rates](const AuditContext& c, const AuditState& s) { return rates(c, s, false); };
    if (moving)
      e.corrected = [rates](const AuditContext& c, const AuditState& s) {
        return rates(c, s, true);
      };
    e.reference = [moving](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Compliance cf = compliance(s, moving == 1);
      return fd1_angles([&](double t) { return compliance_pose(k, s.q + t * s.qd, cf.R_c0(t)); });
    };
    e.tolerance = 1e-6;
    e.tests = {"HybridControl.DnlExactModelErrorFollowsTheSecondOrderEquation"};
    out.push_back(e);
  }
}

// Thesis §3.4.3.1, the 3-D compliance frame: its Jacobian J_c and J̇_c, (3.62)-(3.65).
void add_section_3_4_3_1_compliance_frame_jacobian(std::vector<AuditEntry>& out) {
  {
    AuditEntry e = entry("(3.62)-(3.63)", {"3.62", "3.63"},
                         "compliance-frame Jacobian J_c = diag(cR0, cE^-1 cR0 0E) J");
    e.printed_text = "cẊ = diag(cR0, cE^-1 cR0 0E) J θ̇ = J_c θ̇";
    e.notation_note =
        "holds for a compliance frame fixed in frame 0 (J the analytic Jacobian (1.67)); for the "
        "turning frame of the "
        "sphere task it inherits (3.61)";
    e.accept = compliance_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Matrix3d R_c0 = compliance(s, false).R_c0(0);
      return VectorXd(printed_P(k, s.q, R_c0) * analytic_J(k, s.q) * s.qd);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Matrix3d R_c0 = compliance(s, false).R_c0(0);
      return fd1_angles([&](double t) { return compliance_pose(k, s.q + t * s.qd, R_c0); });
    };
    e.tolerance = 1e-6;
    e.tests = {"HybridControl.DnlExactModelErrorFollowsTheSecondOrderEquation"};
    out.push_back(e);
  }
  // J̇_c: the derivative of J_c = P J along q̇ (constant frame), analytically for the corrected
  // (3.65).
  auto Jc_of = [](const KinematicParameters& k, const JointVector& q, const Matrix3d& R_c0) {
    return Mat6(printed_P(k, q, R_c0) * analytic_J(k, q));
  };
  {
    AuditEntry e =
        entry("(3.64)", {"3.64"},
              "compliance-frame accelerations cẌ = J_c θ̈ + J̇_c θ̇ (J̇_c = dJ_c/dt, constant frame)");
    e.printed_text = "cẌ = J_c θ̈ + J̇_c θ̇";
    e.accept = compliance_regular;
    e.printed = [Jc_of](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Matrix3d R_c0 = compliance(s, false).R_c0(0);
      const VectorXd Jdot_qd =
          fd1([&](double t) { return VectorXd(Jc_of(k, s.q + t * s.qd, R_c0) * s.qd); });
      return VectorXd(Jc_of(k, s.q, R_c0) * s.qdd + Jdot_qd);
    };
    e.reference = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Matrix3d R_c0 = compliance(s, false).R_c0(0);
      return fd2_angles(
          [&](double t) { return compliance_pose(k, s.q + t * s.qd + 0.5 * t * t * s.qdd, R_c0); });
    };
    e.tolerance = 1e-4;
    e.tests = {"HybridControl.DnlExactModelErrorFollowsTheSecondOrderEquation"};
    out.push_back(e);
  }
  {
    AuditEntry e = entry("(3.65)", {"3.65"}, "J̇_c of the 3-D compliance frame");
    e.printed_text = "J̇_c = diag(ċR0, cE^-1 ċR0 0E) J";
    e.corrected_text =
        "J̇_c = Ṗ J + P J̇ with P = diag(cR0, cE^-1 cR0 0E): the printed form keeps only the rate of "
        "cR0 and drops P J̇ "
        "and the rates of the Euler matrices cE^-1, 0E (the planar (3.37) has the P J̇ term)";
    e.consequence =
        "for a constant frame the printed J̇_c is zero, so the J̇_c θ̇ compensation of the DNL law "
        "disappears; lib/puma560/control "
        "uses P J̇ q̇ with P the rotation of base-frame quantities (proofs/hybrid_control.md §2)";
    e.failure_class = FailureClass::substantive;
    e.accept = compliance_regular;
    e.printed = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Matrix3d R_c0_dot = Matrix3d::Zero();  // constant frame
      const Matrix3d R_c0 = compliance(s, false).R_c0(0);
      const Pose X = forward_kinematics_dh(k, s.q);
      const Vector3d e0 = euler_zyz_printed(X.rotation()),
                     ec = euler_zyz_printed(R_c0 * X.rotation());
      Mat6 D = Mat6::Zero();
      D.topLeftCorner<3, 3>() = R_c0_dot;
      D.bottomRightCorner<3, 3>() = euler_rate_matrix_printed(ec(0), ec(1)).inverse() * R_c0_dot *
                                    euler_rate_matrix_printed(e0(0), e0(1));
      return VectorXd(D * analytic_J(k, s.q) * s.qd);
    };
    e.corrected = [](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Matrix3d R_c0 = compliance(s, false).R_c0(0);
      const Pose X = forward_kinematics_dh(k, s.q);
      const Vec6 V = geometric_jacobian(k, s.q) * s.qd;
      const Vector3d e0 = euler_zyz_printed(X.rotation()),
                     ec = euler_zyz_printed(R_c0 * X.rotation());
      const Matrix3d E0 = euler_rate_matrix_printed(e0(0), e0(1)),
                     Ec = euler_rate_matrix_printed(ec(0), ec(1));
      const Vector3d e0_dot = E0.inverse() * V.tail<3>(),
                     ec_dot = Ec.inverse() * (R_c0 * V.tail<3>());
      const EulerZyz a0{e0(0), e0(1), e0(2)}, ac{ec(0), ec(1), ec(2)};
      const Matrix3d E0_dot = euler_zyz_rate_matrix_derivative(a0, e0_dot(0), e0_dot(1));
      const Matrix3d Ec_dot = euler_zyz_rate_matrix_derivative(ac, ec_dot(0), ec_dot(1));
      const Matrix3d Eci = Ec.inverse();
      Mat6 P_dot = Mat6::Zero();
      P_dot.bottomRightCorner<3, 3>() = -Eci * Ec_dot * Eci * R_c0 * E0 + Eci * R_c0 * E0_dot;
      // J̇ of the analytic Jacobian diag(I, E0^-1) J_0E.
      const Mat6 J0E = geometric_jacobian(k, s.q),
                 J0E_dot = geometric_jacobian_derivative(k, s.q, s.qd);
      Mat6 Dinv = Mat6::Identity(), Dinv_dot = Mat6::Zero();
      Dinv.bottomRightCorner<3, 3>() = E0.inverse();
      Dinv_dot.bottomRightCorner<3, 3>() = -E0.inverse() * E0_dot * E0.inverse();
      const Mat6 Ja_dot = Dinv_dot * J0E + Dinv * J0E_dot;
      return VectorXd((P_dot * analytic_J(k, s.q) + printed_P(k, s.q, R_c0) * Ja_dot) * s.qd);
    };
    e.reference = [Jc_of](const AuditContext& c, const AuditState& s) {
      const KinematicParameters k = c.kinematics(s.l6);
      const Matrix3d R_c0 = compliance(s, false).R_c0(0);
      return fd1([&](double t) { return VectorXd(Jc_of(k, s.q + t * s.qd, R_c0) * s.qd); });
    };
    e.tolerance = 1e-6;
    e.tests = {"HybridControl.DnlExactModelErrorFollowsTheSecondOrderEquation"};
    out.push_back(e);
  }
}

}  // namespace

std::vector<AuditEntry> chapter3_entries() {
  std::vector<AuditEntry> out;
  add_section_3_3_2_1_semicircle_trajectory(out);
  add_section_3_3_2_2_slide_profile(out);
  add_section_3_3_2_2_slide_pose(out);
  add_section_3_3_3_1_dnl_position_law(out);
  add_section_3_3_3_1_dnl_model_error_and_force_law(out);
  add_section_3_3_3_1_planar_compliance_frame(out);
  add_section_3_3_3_1_printed_jacobian_derivative(out);
  add_section_3_3_3_2_passive_law(out);
  add_section_3_3_3_2_passive_law_with_model_error(out);
  add_section_3_3_3_2_passive_law_in_contact(out);
  add_section_3_4_2_1_sphere_path(out);
  add_section_3_4_3_1_compliance_frame_pose_and_rates(out);
  add_section_3_4_3_1_compliance_frame_jacobian(out);
  return out;
}

}  // namespace puma::equation_audit

#include "puma560/trajectory/planar_task.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "puma560/internal/field_check.hpp"

namespace puma {

namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

void validate(const PlanarTaskParameters& p) {
  const FieldCheck check("planar task parameters");
  check.non_negative("tool_length_m", p.tool_length_m);
  check.finite("centre_x_m", p.centre_x_m);
  check.finite("centre_z_m", p.centre_z_m);
  check.positive("radius_m", p.radius_m);
  check.that(std::isfinite(p.plane_angle_rad) && std::abs(p.plane_angle_rad) < kPi,
             "plane_angle_rad", "finite and in (-pi, pi)", p.plane_angle_rad);
  check.bang_bang_phase("free_duration_s", p.free_duration_s, "free_acceleration_time_s",
                        p.free_acceleration_time_s);
  check.non_negative("contact_dwell_s", p.contact_dwell_s);
  check.bang_bang_phase("sliding_duration_s", p.sliding_duration_s, "sliding_acceleration_time_s",
                        p.sliding_acceleration_time_s);
  check.finite("sliding_end_r_m", p.sliding_end_r_m);
}

PlanarTrajectory make_planar_trajectory(const PlanarTaskParameters& p, double arm_plane_y_m) {
  validate(p);
  if (!std::isfinite(arm_plane_y_m))
    throw std::invalid_argument("planar task: arm_plane_y_m must be finite (got " +
                                std::to_string(arm_plane_y_m) + ")");
  PlanarTrajectory t;
  t.params = p;
  t.plane_y_m = arm_plane_y_m;
  const double b0 = p.plane_angle_rad;
  // (3.6) corrected: alpha_0 = beta0 + pi, alpha_f = beta0 (clockwise, ending at A).
  t.alpha = bang_bang_profile(b0 + kPi, b0, p.free_duration_s, p.free_acceleration_time_s, 0.0);
  t.contact_time_s = p.free_duration_s;
  t.sliding_start_s = t.contact_time_s + p.contact_dwell_s;
  // (3.13) corrected: r from r0 = rho to r_f, starting when the tool is at rest at A.
  t.r = bang_bang_profile(p.radius_m, p.sliding_end_r_m, p.sliding_duration_s,
                          p.sliding_acceleration_time_s, t.sliding_start_s);
  t.end_time_s = t.r.end_time_s();
  return t;
}

ContactPlane planar_contact_plane(const PlanarTrajectory& t) noexcept {
  const double b0 = t.params.plane_angle_rad, c = std::cos(b0), s = std::sin(b0);
  const double rho = t.params.radius_m;
  ContactPlane plane;
  plane.point_0_m = {t.params.centre_x_m + rho * c, t.plane_y_m, t.params.centre_z_m + rho * s};
  plane.normal_0 = {-s, 0, c};
  plane.tangent_0 = {c, 0, s};
  return plane;
}

PlanarTaskSample planar_task_sample(const PlanarTrajectory& t, double t_s) noexcept {
  const PlanarTaskParameters& p = t.params;
  const double b0 = p.plane_angle_rad, cb0 = std::cos(b0), sb0 = std::sin(b0);
  const double Ox = p.centre_x_m, Oz = p.centre_z_m, rho = p.radius_m;
  PlanarTaskSample out;
  if (t_s < t.contact_time_s) {
    // (3.7)-(3.9); the orientation law (3.2), beta = (alpha + beta0 - pi) / 2, is the polar
    // angle of z_E, so phi = pi/2 - beta = pi - (alpha + beta0) / 2.
    const ProfileSample a = evaluate(t.alpha, t_s);
    const double ca = std::cos(a.s), sa = std::sin(a.s);
    out.X = {Ox + rho * ca, Oz + rho * sa, kPi - 0.5 * (a.s + b0)};
    out.Xd = {-rho * sa * a.s_dot, rho * ca * a.s_dot, -0.5 * a.s_dot};
    out.Xdd = {-rho * ca * a.s_dot * a.s_dot - rho * sa * a.s_ddot,
               -rho * sa * a.s_dot * a.s_dot + rho * ca * a.s_ddot, -0.5 * a.s_ddot};
    out.cartesian.phase = TaskPhase::free_motion;
  } else {
    // (3.14)-(3.16) (the acceleration is r_ddot, printed r_dot); the tool axis along the
    // inward normal: beta = beta0 - pi/2, phi = pi - beta0.
    const ProfileSample r = evaluate(t.r, t_s);
    out.X = {Ox + r.s * cb0, Oz + r.s * sb0, kPi - b0};
    out.Xd = {r.s_dot * cb0, r.s_dot * sb0, 0};
    out.Xdd = {r.s_ddot * cb0, r.s_ddot * sb0, 0};
    out.cartesian.phase = TaskPhase::contact;
  }
  TaskSample& c = out.cartesian;
  c.t_s = t_s;
  c.p_0E_m = {out.X[0], t.plane_y_m, out.X[1]};
  c.v_0E_m_s = {out.Xd[0], 0, out.Xd[1]};
  c.a_0E_m_s2 = {out.Xdd[0], 0, out.Xdd[1]};
  const double cp = std::cos(out.X[2]), sp = std::sin(out.X[2]);
  c.R_0E << cp, 0, sp, 0, 1, 0, -sp, 0, cp;  // RotY(phi), (D.1)
  c.w_0E_rad_s = {0, out.Xd[2], 0};
  c.wd_0E_rad_s2 = {0, out.Xdd[2], 0};
  c.surface_normal_0 = {-sb0, 0, cb0};
  fill_euler_zyz(c);
  return out;
}

}  // namespace puma

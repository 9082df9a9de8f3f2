#include "puma560/trajectory/sphere_task.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Geometry>

#include "puma560/internal/field_check.hpp"

namespace puma {

namespace {

constexpr double kPi = std::numbers::pi;

}  // namespace

Eigen::Vector3d sphere_normal(double u, double v) noexcept {
  // (3.54) divided by rho.
  return {std::sin(u) * std::cos(v), std::sin(u) * std::sin(v), std::cos(u)};
}

Eigen::Matrix3d sphere_contact_rotation(double u, double v) noexcept {
  return rotation_from_euler_zyz({v, u + kPi, v});  // (3.55)
}

void validate(const SphereTaskParameters& p) {
  const FieldCheck check("sphere task parameters");
  check.non_negative("tool_length_m", p.tool_length_m);
  for (int i = 0; i < 3; ++i) {
    check.finite("sphere_centre_0_m[" + std::to_string(i) + "]", p.sphere_centre_0_m[i]);
    check.finite("approach_start_0_m[" + std::to_string(i) + "]", p.approach_start_0_m[i]);
  }
  check.positive("sphere_radius_m", p.sphere_radius_m);
  const EulerZyz& e = p.approach_start_orientation;
  check.finite("approach_start_orientation.alpha_rad", e.alpha_rad);
  check.finite("approach_start_orientation.beta_rad", e.beta_rad);
  check.finite("approach_start_orientation.gamma_rad", e.gamma_rad);
  check.bang_bang_phase("approach_duration_s", p.approach_duration_s,
                        "approach_acceleration_time_s", p.approach_acceleration_time_s);
  check.non_negative("contact_dwell_s", p.contact_dwell_s);
  check.bang_bang_phase("path_duration_s", p.path_duration_s, "path_acceleration_time_s",
                        p.path_acceleration_time_s);
  check.that(
      std::isfinite(p.euler_margin_rad) && p.euler_margin_rad > 0 && p.euler_margin_rad < 0.5 * kPi,
      "euler_margin_rad", "finite and in (0, pi/2)", p.euler_margin_rad);
  const std::string u_range =
      "in [euler_margin_rad, pi - euler_margin_rad] = [" + std::to_string(p.euler_margin_rad) +
      ", " + std::to_string(kPi - p.euler_margin_rad) + "] (Euler singularity at sin u = 0)";
  // u is monotone between its ends, so both ends inside the band keep the whole path inside.
  const auto u_inside = [&](double u) {
    return std::isfinite(u) && u >= p.euler_margin_rad && u <= kPi - p.euler_margin_rad;
  };
  check.that(u_inside(p.u_start_rad), "u_start_rad", u_range, p.u_start_rad);
  check.that(u_inside(p.u_end_rad), "u_end_rad", u_range, p.u_end_rad);
  check.finite("v_start_rad", p.v_start_rad);
  check.finite("v_end_rad", p.v_end_rad);
  const Eigen::Vector3d n = sphere_normal(p.u_start_rad, p.v_start_rad);
  const Eigen::Vector3d p_contact = p.sphere_centre_0_m + p.sphere_radius_m * n;
  check.that((p.approach_start_0_m - p_contact).dot(n) > 0, "approach_start_0_m",
             "strictly outside the tangent plane at the contact point, (p_start - p_contact) . n "
             "> 0, so that the straight approach stays outside the sphere",
             (p.approach_start_0_m - p_contact).dot(n));
}

SphereTrajectory make_sphere_trajectory(const SphereTaskParameters& p) {
  validate(p);
  SphereTrajectory t;
  t.params = p;
  t.approach = bang_bang_profile(0, 1, p.approach_duration_s, p.approach_acceleration_time_s, 0);
  t.contact_time_s = p.approach_duration_s;
  t.path_start_s = t.contact_time_s + p.contact_dwell_s;
  t.u = bang_bang_profile(p.u_start_rad, p.u_end_rad, p.path_duration_s, p.path_acceleration_time_s,
                          t.path_start_s);
  t.v = bang_bang_profile(p.v_start_rad, p.v_end_rad, p.path_duration_s, p.path_acceleration_time_s,
                          t.path_start_s);
  t.end_time_s = t.u.end_time_s();
  t.p_start_0_m = p.approach_start_0_m;
  t.R_start_0 = rotation_from_euler_zyz(p.approach_start_orientation);
  t.p_contact_0_m =
      p.sphere_centre_0_m + p.sphere_radius_m * sphere_normal(p.u_start_rad, p.v_start_rad);
  t.R_contact_0 = sphere_contact_rotation(p.u_start_rad, p.v_start_rad);
  const Eigen::AngleAxisd aa(Eigen::Matrix3d(t.R_start_0.transpose() * t.R_contact_0));
  t.approach_angle_rad = aa.angle();
  if (aa.angle() > 0) t.approach_axis_start = aa.axis();
  return t;
}

TaskSample sphere_task_sample(const SphereTrajectory& t, double t_s) noexcept {
  const SphereTaskParameters& p = t.params;
  TaskSample out;
  out.t_s = t_s;
  if (t_s < t.contact_time_s) {
    out.phase = TaskPhase::free_motion;
    const ProfileSample s = evaluate(t.approach, t_s);
    const Eigen::Vector3d d = t.p_contact_0_m - t.p_start_0_m;
    out.p_0E_m = t.p_start_0_m + s.s * d;
    out.v_0E_m_s = s.s_dot * d;
    out.a_0E_m_s2 = s.s_ddot * d;
    // R = R_start Exp(s theta [k]x): w_0 = theta s_dot R_start k (a fixed direction).
    const Eigen::Vector3d k0 = t.R_start_0 * t.approach_axis_start;
    out.R_0E =
        t.R_start_0 *
        Eigen::AngleAxisd(s.s * t.approach_angle_rad, t.approach_axis_start).toRotationMatrix();
    out.w_0E_rad_s = t.approach_angle_rad * s.s_dot * k0;
    out.wd_0E_rad_s2 = t.approach_angle_rad * s.s_ddot * k0;
    out.surface_normal_0 = sphere_normal(p.u_start_rad, p.v_start_rad);
  } else {
    out.phase = TaskPhase::contact;
    const ProfileSample u = evaluate(t.u, t_s), v = evaluate(t.v, t_s);
    const double cu = std::cos(u.s), su = std::sin(u.s), cv = std::cos(v.s), sv = std::sin(v.s);
    const double rho = p.sphere_radius_m;
    const Eigen::Vector3d n(su * cv, su * sv, cu);
    const Eigen::Vector3d n_u(cu * cv, cu * sv, -su), n_v(-su * sv, su * cv, 0);
    const Eigen::Vector3d n_uv(-cu * sv, cu * cv, 0), n_vv(-su * cv, -su * sv, 0);
    // (3.54) with the centre, and its first and second time derivatives (n_uu = -n).
    out.p_0E_m = p.sphere_centre_0_m + rho * n;
    out.v_0E_m_s = rho * (n_u * u.s_dot + n_v * v.s_dot);
    out.a_0E_m_s2 = rho * (-n * u.s_dot * u.s_dot + 2 * n_uv * u.s_dot * v.s_dot +
                           n_vv * v.s_dot * v.s_dot + n_u * u.s_ddot + n_v * v.s_ddot);
    // (3.55): (alpha, beta, gamma) = (v, u + pi, v); w = E_zyz e_dot (1.63),
    // w_dot = E_zyz e_ddot + E_zyz_dot e_dot.
    const EulerZyz e{v.s, u.s + kPi, v.s};
    const Eigen::Vector3d ed(v.s_dot, u.s_dot, v.s_dot), edd(v.s_ddot, u.s_ddot, v.s_ddot);
    out.R_0E = rotation_from_euler_zyz(e);
    const Eigen::Matrix3d E = euler_zyz_rate_matrix(e);
    out.w_0E_rad_s = E * ed;
    out.wd_0E_rad_s2 = E * edd + euler_zyz_rate_matrix_derivative(e, ed[0], ed[1]) * ed;
    out.surface_normal_0 = n;
  }
  fill_euler_zyz(out);
  return out;
}

}  // namespace puma

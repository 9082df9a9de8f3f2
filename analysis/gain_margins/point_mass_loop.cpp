#include "point_mass_loop.hpp"

#include <algorithm>

namespace puma::gain_margins {

ForceLoopModel point_mass_model(const PointMassLoop& p) {
  const double mt = p.mass_kg + p.M_e_kg;  // robot and environment move together
  const double c = p.compensate_measured_force ? 1.0 : 0.0;
  ForceLoopModel m;
  m.A_p.resize(2, 2);
  m.A_p << 0, 1, -p.k_e_N_m / mt, -p.B_e_N_s_m / mt;
  m.B_p.resize(2, 1);
  m.B_p << 0, 1 / mt;
  m.K_pos.resize(1, 2);
  m.K_pos << c * p.k_e_N_m, 0;  // + J^T F_e with F = k_e x
  m.b_dir = Eigen::VectorXd::Ones(1);
  m.C_u.resize(2);
  m.C_u << -p.K_f * p.k_e_N_m, -p.K_fv;  // (3.28): -K_f F - K_fv x'
  m.k_z = p.K_fi;
  m.C_z.resize(2);
  m.C_z << -p.k_e_N_m, 0;  // z' = F^d - k_e x
  return m;
}

std::vector<double> point_mass_polynomial(const PointMassLoop& p) {
  const double c = p.compensate_measured_force ? 1.0 : 0.0;
  return {p.mass_kg + p.M_e_kg, p.K_fv + p.B_e_N_s_m, (p.K_f + 1 - c) * p.k_e_N_m,
          p.K_fi * p.k_e_N_m};
}

PointMassRouth point_mass_routh(const PointMassLoop& p) {
  const std::vector<double> a = point_mass_polynomial(p);
  const double mt = p.mass_kg + p.M_e_kg;
  const double c = p.compensate_measured_force ? 1.0 : 0.0;
  const double Kf_eff = p.K_f + 1 - c;
  PointMassRouth r;
  r.stable = a[0] > 0 && a[1] > 0 && a[2] > 0 && a[3] > 0 && a[1] * a[2] > a[0] * a[3];
  r.hurwitz_margin = (a[1] * a[2] - a[0] * a[3]) / (a[1] * a[2]);
  r.max_stable_K_fi = (p.K_fv + p.B_e_N_s_m) * Kf_eff / mt;
  r.min_stable_K_fv = std::max(0.0, mt * p.K_fi / Kf_eff - p.B_e_N_s_m);
  r.min_stable_K_f = mt * p.K_fi / (p.K_fv + p.B_e_N_s_m) - (1 - c);
  r.max_stable_mass_kg = (p.K_fv + p.B_e_N_s_m) * Kf_eff / p.K_fi - p.M_e_kg;
  r.kappa_lower = c == 1 ? std::max(0.0, (mt * p.K_fi / p.K_f - p.B_e_N_s_m) / p.K_fv) : 0.0;
  return r;
}

}  // namespace puma::gain_margins

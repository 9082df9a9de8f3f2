#include "verification.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>
#include <random>
#include <vector>

#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/inverse_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"
#include "puma560/kinematics/rotation_error.hpp"
#include "puma560/kinematics/singularities.hpp"
#include "puma560/model/angles.hpp"
#include "puma560/output/number_format.hpp"
#include "verification_support.hpp"

namespace puma::cli {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;

// Thresholds of the checks.
constexpr double kModelDataTolerance = 1e-12;  // DH entries vs SPEC Table 1.1 (m, rad)
constexpr double kFkTolerance = 1e-9;          // max |T_closed - T_dh|
constexpr double kIkResidualTolerance = 1e-9;  // FK residual of every IK solution
// rad: "q is among the solutions mod 2 pi". Branches are O(1) apart except near a
// singularity, where the joint-space error of a correct solution grows like eps / distance
// (1.4e-9 rad seen at s5 = 2e-5 with the elbow factor 4e-4 m); the residual bound is the
// accuracy claim.
constexpr double kIkMatchTolerance = 1e-6;
constexpr double kFdTolerance = 1e-6;       // max |J - J_fd|
constexpr double kFdStep = 1e-6;            // rad, central differences
constexpr double kDetTolerance = 1e-9;      // relative |det_closed - det(J)|
constexpr double kDetAbsTolerance = 1e-12;  // absolute |det_closed - det(J)| (m^2)
constexpr double kHandTolerance = 1e-12;    // m
// The second tool length of every check, so that the tool terms (1.9), (1.13), (1.68) are
// exercised even when the model's l6 is 0.
constexpr double kExtraToolLength_m = 0.1;

// SPEC.md Table 1.1 (modified DH, Craig).
constexpr std::array<double, kDof> kSpecAlphaPrev_deg = {0, -90, 0, 90, -90, 90};
constexpr std::array<double, kDof> kSpecAPrev_m = {0, 0, 0.4318, -0.0203, 0, 0};
constexpr std::array<double, kDof> kSpecD_m = {0, 0.2435, -0.0934, 0.4331, 0, 0};
// SPEC.md sanity value: the wrist centre at qz is (a2 + a3, d2 + d3, d4).
const Eigen::Vector3d kSpecWristAtQz(0.4115, 0.1501, 0.4331);

bool within_limits(const Model& model, const JointVector& q) {
  return ((q - model.lower_limits_rad()).array() >= 0).all() &&
         ((model.upper_limits_rad() - q).array() >= 0).all();
}

// Two kinematic parameter sets: the model's tool length and that plus 0.1 m. Sample i uses
// set i % 2.
struct ToolVariants {
  std::array<KinematicParameters, 2> p;
  const KinematicParameters& operator[](std::size_t i) const { return p[i % 2]; }
  Json lengths() const { return Json::array({p[0].tool_length_m, p[1].tool_length_m}); }
};

Json check_model_data(const Model& model) {
  double worst = 0;
  std::string worst_key = "none";
  auto compare = [&](double value, double spec, const std::string& key) {
    const double dev = std::abs(value - spec);
    if (!(dev <= worst)) {  // also catches NaN
      worst = dev;
      worst_key = key;
    }
  };
  for (int i = 0; i < kDof; ++i) {
    const DhRow& r = model.joints[i].dh;
    const std::string k = "joints[" + std::to_string(i) + "].dh.";
    compare(r.alpha_prev_rad, kSpecAlphaPrev_deg[i] * kDeg, k + "alpha_prev_deg");
    compare(r.a_prev_m, kSpecAPrev_m[i], k + "a_prev_m");
    compare(r.d_m, kSpecD_m[i], k + "d_m");
  }
  Json named;
  bool named_ok = true;
  const std::array<std::pair<const char*, JointVector>, 3> poses = {
      {{"qz", qz()}, {"qr", qr()}, {"qstretch", qstretch()}}};
  for (const auto& [name, q] : poses) {
    const bool in = within_limits(model, q);
    named[name] = in;
    named_ok = named_ok && in;
  }
  Json limits = Json::array();
  for (const Joint& j : model.joints) limits.push_back({j.lower_limit_rad, j.upper_limit_rad});

  Json d = {{"name", model.name},
            {"origin", model.origin},
            {"max_dh_deviation", worst},
            {"worst_dh_entry", worst_key},
            {"named_poses_within_limits", named},
            {"joint_limits_rad", limits},
            {"tool_length_m", model.tool_length_m},
            {"gravity_m_s2", model.gravity_m_s2}};
  const bool pass = worst <= kModelDataTolerance && named_ok;
  const std::string summary =
      std::string("model loaded and validated; DH table ") +
      (worst <= kModelDataTolerance ? "equals" : "differs from") + " SPEC Table 1.1" +
      (worst <= kModelDataTolerance ? "" : " (worst " + worst_key + ")") +
      (named_ok ? "; qz, qr, qstretch within limits" : "; a named pose is outside the limits");
  return check("model_data", "Model data: DH table vs SPEC Table 1.1, named poses within limits",
               "SPEC.md Table 1.1; thesis Table 1.1", "max |DH entry - Table 1.1| (m, rad)", worst,
               kModelDataTolerance, pass, summary, d);
}

Json check_fk(const ToolVariants& P, const std::vector<JointVector>& states) {
  double worst = 0;
  std::size_t worst_i = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const Eigen::Matrix4d Tc = forward_kinematics(P[i], states[i]).matrix();
    const Eigen::Matrix4d Td = forward_kinematics_dh(P[i], states[i]).matrix();
    const double dev = (Tc - Td).cwiseAbs().maxCoeff();
    if (!(dev <= worst)) {
      worst = dev;
      worst_i = i;
    }
  }
  Json d = {{"states", states.size()},
            {"tool_lengths_m", P.lengths()},
            {"max_abs_deviation", worst},
            {"worst_state", json_array(states[worst_i])}};
  return check("fk_closed_vs_dh", "FK closed form vs product of DH transforms",
               "thesis (1.2)-(1.13)", "max |T_closed - T_dh| over entries", worst, kFkTolerance,
               worst <= kFkTolerance,
               std::to_string(states.size()) + " states, max deviation of T entries", d);
}

// Joint-space distance modulo 2 pi.
double distance_mod_2pi(const JointVector& a, const JointVector& b) {
  double m = 0;
  for (int j = 0; j < kDof; ++j) m = std::max(m, angle_distance(a[j], b[j]));
  return m;
}

Json check_ik(const ToolVariants& P, const std::vector<JointVector>& states) {
  // A pose the IK reports as singular has merged (or continuous) branches: the generating
  // q is then only within ~sqrt(singular tolerance) of a representative, so "q is among
  // the solutions" is required of the regular poses; the residual bound holds for all.
  std::size_t found = 0, regular = 0, found_regular = 0;
  double worst_residual = 0;      // recomputed here by the DH product
  double worst_lib_residual = 0;  // as reported by inverse_kinematics
  double worst_match = 0, worst_match_regular = 0;
  std::size_t worst_match_i = 0, worst_match_regular_i = 0;
  std::map<int, std::size_t> by_count;
  std::map<std::string, std::size_t> by_status;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const Pose X = forward_kinematics_dh(P[i], states[i]);
    const IkResult r = inverse_kinematics(P[i], X);
    ++by_count[r.count];
    ++by_status[to_string(r.status)];
    double best = std::numeric_limits<double>::infinity();
    for (int s = 0; s < r.count; ++s) {
      const IkSolution& sol = r.solutions[s];
      const Pose Xs = forward_kinematics_dh(P[i], sol.q_rad);
      const double res = std::max((Xs.translation() - X.translation()).norm(),
                                  rotation_angle_between(X.linear(), Xs.linear()));
      if (!(res <= worst_residual)) worst_residual = res;
      if (!(sol.residual() <= worst_lib_residual)) worst_lib_residual = sol.residual();
      best = std::min(best, distance_mod_2pi(sol.q_rad, states[i]));
    }
    const bool is_regular = r.status == IkStatus::regular;
    const bool hit = best <= kIkMatchTolerance;
    found += hit ? 1 : 0;
    regular += is_regular ? 1 : 0;
    found_regular += (is_regular && hit) ? 1 : 0;
    if (!(best <= worst_match)) {
      worst_match = best;
      worst_match_i = i;
    }
    if (is_regular && !(best <= worst_match_regular)) {
      worst_match_regular = best;
      worst_match_regular_i = i;
    }
  }
  Json counts, statuses;
  for (const auto& [n, k] : by_count) counts[std::to_string(n)] = k;
  for (const auto& [s, k] : by_status) statuses[s] = k;
  Json d = {{"poses", states.size()},
            {"tool_lengths_m", P.lengths()},
            {"generating_q_found", found},
            {"regular_poses", regular},
            {"generating_q_found_regular", found_regular},
            {"match_tolerance_rad", kIkMatchTolerance},
            {"worst_match_distance_rad", worst_match},
            {"worst_match_distance_regular_rad", worst_match_regular},
            {"worst_match_state", json_array(states[worst_match_i])},
            {"worst_match_regular_state", json_array(states[worst_match_regular_i])},
            {"worst_residual", worst_residual},
            {"worst_residual_reported_by_ik", worst_lib_residual},
            {"poses_by_solution_count", counts},
            {"poses_by_status", statuses}};
  const double value = std::max(worst_residual, worst_lib_residual);
  const bool pass = found_regular == regular && value <= kIkResidualTolerance;
  std::string per_count;
  for (const auto& [n, k] : by_count)
    per_count += (per_count.empty() ? "" : ", ") + std::to_string(k) + " with " + std::to_string(n);
  std::string summary =
      std::to_string(found) + "/" + std::to_string(states.size()) + " poses give back q";
  if (regular != states.size())
    summary += " (" + std::to_string(found_regular) + "/" + std::to_string(regular) + " regular)";
  summary += "; solutions per pose: " + per_count;
  return check("ik_round_trip", "IK round trip: q -> FK -> all IK solutions",
               "thesis (1.19)-(1.59)", "worst FK residual of any solution (m or rad)", value,
               kIkResidualTolerance, pass, summary, d);
}

// vee of the skew-symmetric part of S.
Eigen::Vector3d vee(const Eigen::Matrix3d& S) {
  return 0.5 * Eigen::Vector3d(S(2, 1) - S(1, 2), S(0, 2) - S(2, 0), S(1, 0) - S(0, 1));
}

// Central differences of the DH-product FK: [v_P; omega] columns in frame 0.
Matrix6 finite_difference_jacobian(const KinematicParameters& p, const JointVector& q,
                                   JacobianPoint point) {
  auto position = [&](const LinkFrames& f) {
    return point == JacobianPoint::tool ? f.X_0E().translation() : f.X_06().translation();
  };
  const Eigen::Matrix3d R = link_frames(p, q).X_0E().linear();
  Matrix6 J;
  for (int i = 0; i < kDof; ++i) {
    JointVector qp = q, qm = q;
    qp[i] += kFdStep;
    qm[i] -= kFdStep;
    const LinkFrames fp = link_frames(p, qp), fm = link_frames(p, qm);
    J.block<3, 1>(0, i) = (position(fp) - position(fm)) / (2 * kFdStep);
    // dR/dq_i = [omega_i]x R.
    J.block<3, 1>(3, i) =
        vee((fp.X_0E().linear() - fm.X_0E().linear()) * R.transpose() / (2 * kFdStep));
  }
  return J;
}

Json check_jacobian(const ToolVariants& P, const std::vector<JointVector>& states) {
  double worst = 0;
  std::size_t worst_i = 0;
  std::string worst_combo = "none";
  for (std::size_t i = 0; i < states.size(); ++i) {
    const JointVector& q = states[i];
    const Eigen::Matrix3d Rt = forward_kinematics_dh(P[i], q).linear().transpose();
    for (JacobianPoint point : {JacobianPoint::tool, JacobianPoint::wrist}) {
      const Matrix6 Jfd_base = finite_difference_jacobian(P[i], q, point);
      Matrix6 Jfd_tool;
      Jfd_tool.topRows<3>() = Rt * Jfd_base.topRows<3>();
      Jfd_tool.bottomRows<3>() = Rt * Jfd_base.bottomRows<3>();
      for (JacobianFrame frame : {JacobianFrame::base, JacobianFrame::tool}) {
        const Matrix6 J = geometric_jacobian(P[i], q, point, frame);
        const Matrix6& Jfd = frame == JacobianFrame::base ? Jfd_base : Jfd_tool;
        const double dev = (J - Jfd).cwiseAbs().maxCoeff();
        if (!(dev <= worst)) {
          worst = dev;
          worst_i = i;
          worst_combo = std::string("point ") + (point == JacobianPoint::tool ? "tool" : "wrist") +
                        ", frame " + (frame == JacobianFrame::base ? "base" : "tool");
        }
      }
    }
  }
  Json d = {{"states", states.size()},
            {"tool_lengths_m", P.lengths()},
            {"step_rad", kFdStep},
            {"combinations", Json::array({"point tool, frame base", "point tool, frame tool",
                                          "point wrist, frame base", "point wrist, frame tool"})},
            {"max_abs_deviation", worst},
            {"worst_combination", worst_combo},
            {"worst_state", json_array(states[worst_i])}};
  return check("jacobian_vs_fd", "Geometric Jacobian vs central finite differences of FK",
               "thesis (1.68), (1.70)", "max |J - J_fd| over entries", worst, kFdTolerance,
               worst <= kFdTolerance,
               std::to_string(states.size()) + " states x {tool, wrist} x {base, tool}, step " +
                   significant(kFdStep, 4) + " rad",
               d);
}

Json check_determinant(const ToolVariants& P, const std::vector<JointVector>& states) {
  // |det J| <= a2 r (a2 + r), r = sqrt(a3^2 + d4^2): the bound of the three factors. Near
  // zero the relative deviation measures only the rounding of det(J) (absolute ~1e-16), so
  // it is taken over the states with |det J| >= kDetRelativeFloor * that bound, and the
  // absolute deviation over all states.
  const KinematicParameters& p = P[0];
  const double r = std::hypot(p.a3_m, p.d4_m);
  const double det_bound = std::abs(p.a2_m) * r * (std::abs(p.a2_m) + r);
  constexpr double kDetRelativeFloor = 1e-4;
  double worst_rel = 0, worst_abs = 0, min_abs_det = std::numeric_limits<double>::infinity();
  std::size_t worst_i = 0, relative_states = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    const double dc = jacobian_determinant(P[i], states[i]);
    bool counted = false;
    for (JacobianPoint point : {JacobianPoint::tool, JacobianPoint::wrist})
      for (JacobianFrame frame : {JacobianFrame::base, JacobianFrame::tool}) {
        const double dn = geometric_jacobian(P[i], states[i], point, frame).determinant();
        const double abs_dev = std::abs(dc - dn);
        if (!(abs_dev <= worst_abs)) worst_abs = abs_dev;
        min_abs_det = std::min(min_abs_det, std::abs(dn));
        const double scale = std::max(std::abs(dc), std::abs(dn));
        if (scale < kDetRelativeFloor * det_bound) continue;
        counted = true;
        const double rel = abs_dev / scale;
        if (!(rel <= worst_rel)) {
          worst_rel = rel;
          worst_i = i;
        }
      }
    if (counted) ++relative_states;
  }
  Json d = {{"states", states.size()},
            {"tool_lengths_m", P.lengths()},
            {"det_bound", det_bound},
            {"relative_floor", kDetRelativeFloor},
            {"states_in_relative_metric", relative_states},
            {"max_relative_deviation", worst_rel},
            {"max_abs_deviation", worst_abs},
            {"abs_threshold", kDetAbsTolerance},
            {"min_abs_det", min_abs_det},
            {"worst_state", json_array(states[worst_i])}};
  const bool pass = worst_rel <= kDetTolerance && worst_abs <= kDetAbsTolerance;
  return check(
      "det_closed_vs_numeric", "det J closed form vs determinant of the geometric Jacobian",
      "thesis section 1.3.3.1 (corrected, proofs/errata.md)",
      "max |det_closed - det J| / |det J| where |det J| >= 1e-4 a2 r (a2 + r)", worst_rel,
      kDetTolerance, pass,
      std::to_string(states.size()) + " states, every point and frame; max abs deviation " +
          significant(worst_abs, 4) + " (limit " + significant(kDetAbsTolerance, 4) + ")",
      d);
}

Json check_hand_values(const Model& model) {
  const KinematicParameters p0 = kinematic_parameters(model, 0.0);
  const Eigen::Vector3d w = wrist_centre(p0, qz());
  const Eigen::Vector3d fk = forward_kinematics(p0, qz()).translation();
  const Eigen::Vector3d dh = forward_kinematics_dh(p0, qz()).translation();
  const double dev = std::max({(w - kSpecWristAtQz).cwiseAbs().maxCoeff(),
                               (fk - kSpecWristAtQz).cwiseAbs().maxCoeff(),
                               (dh - kSpecWristAtQz).cwiseAbs().maxCoeff()});
  Json d = {{"expected", json_array(kSpecWristAtQz)},
            {"wrist_centre", json_array(w)},
            {"fk_closed_form_l6_0", json_array(fk)},
            {"fk_dh_product_l6_0", json_array(dh)},
            {"max_abs_deviation", dev}};
  return check("hand_values_qz", "Wrist centre at qz equals (a2 + a3, d2 + d3, d4)",
               "SPEC.md sanity value", "max |p - (0.4115, 0.1501, 0.4331)| (m)", dev,
               kHandTolerance, dev <= kHandTolerance,
               "wrist_centre, closed-form FK and DH-product FK at qz with l6 = 0", d);
}

}  // namespace

Json run_verification(const Model& model, const VerifySettings& s) {
  ToolVariants P{{kinematic_parameters(model),
                  kinematic_parameters(model, model.tool_length_m + kExtraToolLength_m)}};
  const std::vector<JointVector> states = random_states(model, s.samples, s.seed);

  Json out = {{"program", "puma verify"},
              {"version", PUMA_VERSION},
              {"commit", PUMA_GIT_COMMIT},
              {"model", {{"name", model.name}, {"origin", model.origin}}},
              {"settings",
               {{"samples", s.samples},
                {"seed", s.seed},
                {"random_states", "uniform inside the joint limits, std::mt19937_64(seed)"},
                {"tool_lengths_m", P.lengths()},
                {"tool_length_of_sample_i", "tool_lengths_m[i % 2]"},
                {"dynamics", dynamics_settings(s)}}}};
  out["checks"] = Json::array({check_model_data(model), check_fk(P, states), check_ik(P, states),
                               check_jacobian(P, states), check_determinant(P, states),
                               check_hand_values(model)});
  for (Json& c : dynamics_checks(model, s)) out["checks"].push_back(std::move(c));
  int passed = 0;
  for (const Json& c : out["checks"]) passed += c["pass"].get<bool>() ? 1 : 0;
  out["passed"] = passed;
  out["failed"] = static_cast<int>(out["checks"].size()) - passed;
  out["all_pass"] = passed == static_cast<int>(out["checks"].size());
  return out;
}

bool all_checks_pass(const Json& summary) { return summary.at("all_pass").get<bool>(); }

}  // namespace puma::cli

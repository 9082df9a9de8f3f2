// puma ik: every solution of X_0E(q) = P, (1.19)-(1.59), each with its branch label, FK
// residual and flags, and the status of the pose (regular, singular, unreachable_*,
// outside_joint_limits).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "common_options.hpp"
#include "json_output.hpp"
#include "puma560/kinematics/ik_names.hpp"
#include "puma560/kinematics/inverse_kinematics.hpp"
#include "text_output.hpp"

namespace puma::cli {

namespace {

// What `puma --help` and `puma ik --help` say of the command besides its options.
constexpr CommandHelp kHelp{
    .summary = "inverse kinematics: all (up to eight) solutions for a tool pose",
    .description =
        R"(Analytic inverse kinematics of the PUMA 560, (1.19)-(1.59): up to eight solutions
(two shoulder x two elbow x wrist flip (1.59)), each labelled and checked by
forward kinematics. Unreachable or singular poses are reported in "status", not
as errors.)",
    .notes = {R"(JSON output: {"status": "regular" | "singular" | "unreachable_shoulder" |
"unreachable_elbow" | "outside_joint_limits", "singularities": ["shoulder",
"elbow", "wrist" (those present)], "solutions": [{"q": [6 angles, rad],
"config": "left|right/up|down/no_flip|flip", "residual": max(position_error,
rotation_error), "position_error": m, "rotation_error": rad, "flags": [...]}],
"rejected_by_limits": n}.)",
              kVectorSyntaxNote,
              R"(Exit status: 0 when the computation ran, whatever the IK status; 2 on bad usage
or bad input (non-orthonormal pose, NaN, wrong count, invalid --model file).)"},
};

struct IkSettings {
  std::vector<double> pose;  // the top 3x4 of T, row-major
  std::optional<double> tool_length_m;
  bool limits = false;
  std::vector<double> seed;  // as given: radians, or degrees with --deg; empty without --seed
  std::string seed_metric;   // "l2" or "linf"; empty without --seed-metric
  bool deg = false;
  std::optional<std::string> model_file;
  bool json = false;
};

void declare_ik_options(CommandOptions& o, IkSettings& s) {
  add_numbers_option(o, "--pose", "P",
                     "the desired tool pose X_0E: the top 3x4 of the homogeneous\n"
                     "transform T, row-major (12 numbers: r11 r12 r13 px r21 ... pz), metres;\n"
                     "the rotation must be orthonormal with det +1 (within 1e-9)",
                     12, s.pose)
      ->required();
  add_tool_option(o, s.tool_length_m);
  o.flag("--limits",
         "keep only solutions inside the model's joint limits (each joint\n"
         "shifted by the multiple of 2 pi that puts it inside)",
         s.limits);
  add_joint_vector_option(o, "--seed", "Q",
                          "order solutions by distance to this configuration, shift\n"
                          "angles to the 2 pi alias nearest it, and take theta4 from it at a\n"
                          "wrist singularity; each angle within\n"
                          "+-1000 rad",
                          s.seed);
  add_choice_option(o, "--seed-metric", {"l2", "linf"},
                    "distance used to order the solutions by the seed: l2 (Euclidean,\n"
                    "default) or linf (largest single-joint difference)",
                    s.seed_metric);
  add_deg_option(o, "the --seed", s.deg);
  add_model_option(o, s.model_file);
  add_json_option(o, s.json);
}

// The top 3x4 of T, row-major.
Pose pose_from_rows(const std::vector<double>& v) {
  Eigen::Matrix4d T = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) T(r, c) = v[4 * r + c];
  Pose X;
  X.matrix() = T;
  return X;
}

int run_ik(const IkSettings& s) {
  const Pose X_0E = pose_from_rows(s.pose);
  IkOptions options;
  options.apply_joint_limits = s.limits;
  if (!s.seed.empty()) {
    options.seed_rad = joint_vector(s.seed, s.deg);
    for (int j = 0; j < puma::kDof; ++j)
      if (std::abs((*options.seed_rad)[j]) > puma::kMaxSeedAngleRad)
        throw UsageError("--seed: entry " + std::to_string(j + 1) +
                         " is beyond +-1000 rad (a double that large cannot hold an angle "
                         "precisely enough for its 2 pi alias to reproduce the pose)");
  }
  if (!s.seed_metric.empty()) {
    if (!options.seed_rad) throw UsageError("--seed-metric needs --seed");
    options.seed_distance = s.seed_metric == "linf" ? SeedDistance::linf : SeedDistance::l2;
  }
  const Model model = model_from_file(s.model_file);
  const KinematicParameters p = kinematics_with_tool(model, s.tool_length_m);

  const IkResult r = inverse_kinematics(p, X_0E, options);  // invalid pose: invalid_argument

  if (s.json) {
    Json out;
    out["status"] = to_string(r.status);
    out["singularities"] = singularity_name_list(r.singularities);
    out["solutions"] = Json::array();
    for (int i = 0; i < r.count; ++i) {
      const IkSolution& s = r.solutions[i];
      Json js;
      js["q"] = json_array(s.q_rad);
      js["config"] = to_string(s.branch);
      js["residual"] = s.residual();
      js["position_error"] = s.position_error_m;
      js["rotation_error"] = s.rotation_error_rad;
      js["flags"] = ik_flag_name_list(s.flags);
      out["solutions"].push_back(js);
    }
    out["rejected_by_limits"] = r.rejected_by_limits;
    std::cout << dump_json(out);
    return 0;
  }

  std::string sing;
  for (const std::string& n : singularity_name_list(r.singularities))
    sing += (sing.empty() ? "" : ", ") + n;
  std::cout << "inverse kinematics (1.19)-(1.59), l6 = " << format_double(p.tool_length_m) << " m"
            << (options.apply_joint_limits ? ", joint limits on" : "")
            << (options.seed_rad ? ", ordered by distance to the seed" : "") << "\n"
            << "status:             " << to_string(r.status) << "\n"
            << "singularities:      " << (sing.empty() ? "none" : sing) << "\n"
            << "solutions:          " << r.count
            << (r.infinitely_many() ? " (representatives of a continuum)" : "") << "\n"
            << "rejected by limits: " << r.rejected_by_limits << "\n";
  // Left-aligned in `width` characters: 18 for the branch label, kNumberWidth for a number.
  auto column = [](std::string text, std::size_t width = kNumberWidth) {
    text.resize(std::max(text.size(), width), ' ');
    return text;
  };
  if (r.count > 0) {
    std::cout << "\n  # " << column("config", 18) << " ";
    for (const char* h : {"q1 (rad)", "q2", "q3", "q4", "q5", "q6", "residual"})
      std::cout << column(h) << " ";
    std::cout << "flags\n";
  }
  for (int i = 0; i < r.count; ++i) {
    const IkSolution& s = r.solutions[i];
    std::string flags;
    for (const std::string& f : ik_flag_name_list(s.flags)) flags += (flags.empty() ? "" : ",") + f;
    std::cout << "  " << i + 1 << " " << column(to_string(s.branch), 18) << " ";
    for (int j = 0; j < kDof; ++j) std::cout << column(number(s.q_rad[j])) << " ";
    std::cout << column(number(s.residual())) << " " << (flags.empty() ? "-" : flags) << "\n";
  }
  return 0;
}

}  // namespace

Command ik_command() { return make_command("ik", kHelp, declare_ik_options, run_ik); }

}  // namespace puma::cli

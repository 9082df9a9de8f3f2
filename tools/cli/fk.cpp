// puma fk: the tool pose X_0E(q) by the closed form (1.11)-(1.13), its position and its
// Z-Y-Z Euler angles (1.15)-(1.17).
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "common_options.hpp"
#include "json_output.hpp"
#include "puma560/kinematics/euler_zyz.hpp"
#include "puma560/kinematics/forward_kinematics.hpp"
#include "text_output.hpp"

namespace puma::cli {

namespace {

// What `puma --help` and `puma fk --help` say of the command besides its options.
constexpr CommandHelp kHelp{
    .summary = "forward kinematics: tool pose, position and Z-Y-Z Euler angles at q",
    .description = R"(Forward kinematics of the PUMA 560: the tool pose X_0E (frame E = frame 6
translated by l6 along z6) by the closed form (1.11)-(1.13), its position and its
Z-Y-Z Euler angles (1.15)-(1.17).)",
    .notes = {R"(JSON output: {"T": the 4x4 homogeneous transform, 16 numbers row-major,
"position": [x, y, z] (m), "zyz": [alpha, beta, gamma] (rad),
"zyz_case": "regular" | "beta_zero" | "beta_pi"} (at sin(beta) = 0 only
alpha + gamma, or gamma - alpha, is defined and alpha is set to 0).)",
              kVectorSyntaxNote, kExitCodeNote},
};

const char* to_string(EulerCase c) {
  switch (c) {
    case EulerCase::regular: return "regular";
    case EulerCase::beta_zero: return "beta_zero";
    case EulerCase::beta_pi: return "beta_pi";
  }
  return "unknown";
}

struct FkSettings {
  ConfigurationSettings at;
  std::optional<std::string> model_file;
  bool json = false;
};

void declare_fk_options(CommandOptions& o, FkSettings& s) {
  add_configuration_options(o, s.at);
  add_model_option(o, s.model_file);
  add_json_option(o, s.json);
}

int run_fk(const FkSettings& s) {
  const JointVector q = joint_vector(s.at.q, s.at.deg);
  const Model model = model_from_file(s.model_file);
  const KinematicParameters p = kinematics_with_tool(model, s.at.tool_length_m);

  const Pose X_0E = forward_kinematics(p, q);
  const Eigen::Matrix4d& T = X_0E.matrix();
  require_finite_result(T, "X_0E");
  const Eigen::Vector3d p_0E = X_0E.translation();
  const EulerZyzResult e = euler_zyz_from_rotation(X_0E.linear());
  const Eigen::Vector3d zyz(e.angles.alpha_rad, e.angles.beta_rad, e.angles.gamma_rad);

  if (s.json) {
    Json out;
    out["T"] = json_row_major(T);
    out["position"] = json_array(p_0E);
    out["zyz"] = json_array(zyz);
    out["zyz_case"] = to_string(e.euler_case);
    std::cout << dump_json(out);
    return 0;
  }
  std::cout << "tool pose X_0E, closed form (1.11)-(1.13), l6 = " << format_double(p.tool_length_m)
            << " m\n"
            << "q (rad):           " << number_row(q) << "\n"
            << "T:\n";
  for (int r = 0; r < 4; ++r) std::cout << "  " << number_row(T.row(r).transpose()) << "\n";
  std::cout << "position (m):      " << number_row(p_0E) << "\n"
            << "zyz (rad):         " << number_row(zyz) << "   (alpha, beta, gamma; "
            << to_string(e.euler_case) << ")\n";
  return 0;
}

}  // namespace

Command fk_command() { return make_command("fk", kHelp, declare_fk_options, run_fk); }

}  // namespace puma::cli

// puma jac: the geometric Jacobian (1.68)/(1.70) at q for a chosen point and frame, its
// determinant and singular-value measures.
#include <Eigen/LU>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "command.hpp"
#include "common_options.hpp"
#include "json_output.hpp"
#include "puma560/kinematics/differential_inverse.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/kinematics/singularities.hpp"
#include "text_output.hpp"

namespace puma::cli {

namespace {

// What `puma --help` and `puma jac --help` say of the command besides its options.
constexpr CommandHelp kHelp{
    .summary = "geometric Jacobian at q, its determinant and singular values",
    .description =
        R"(The geometric Jacobian of the PUMA 560 by the column formula (1.70), moved to the
tool point by (1.68): [v_P; omega] = J q_dot, rows (vx vy vz wx wy wz), columns
joints 1..6, both halves expressed in the chosen frame.)",
    .notes = {R"(JSON output: {"J": 6 rows of 6 numbers, "det": det J computed from that matrix,
"det_closed_form": -a2 (d4 c3 - a3 s3)(d4 s23 + a2 c2 + a3 c23) s5,
"sigma_min": smallest singular value, "manipulability": sqrt(det(J J^T)),
"condition_number": sigma_max / sigma_min, null (infinite) when sigma_min is a
numerical zero, below 16 eps sigma_max: at a singularity and within rounding of one,
where the sign of det J is rounding noise too}. det J does not depend on l6, the point
or the frame.)",
              kVectorSyntaxNote, kExitCodeNote},
};

struct JacSettings {
  ConfigurationSettings at;
  std::string frame_name = "base";
  std::string point_name = "tool";
  std::optional<std::string> model_file;
  bool json = false;
};

void declare_jac_options(CommandOptions& o, JacSettings& s) {
  add_configuration_options(o, s.at);
  add_choice_option(o, "--frame", {"base", "tool"},
                    "frame both halves of the twist are expressed in: base (frame 0,\n"
                    "default) or tool (frame E)",
                    s.frame_name);
  add_choice_option(o, "--point", {"tool", "wrist"},
                    "point whose linear velocity J gives: tool (origin of frame E,\n"
                    "default) or wrist (the wrist centre, origin of frames 4, 5, 6)",
                    s.point_name);
  add_model_option(o, s.model_file);
  add_json_option(o, s.json);
}

int run_jac(const JacSettings& s) {
  const JointVector q = joint_vector(s.at.q, s.at.deg);
  const std::string& frame_name = s.frame_name;
  const std::string& point_name = s.point_name;
  const Model model = model_from_file(s.model_file);
  const KinematicParameters p = kinematics_with_tool(model, s.at.tool_length_m);

  const JacobianFrame frame = frame_name == "tool" ? JacobianFrame::tool : JacobianFrame::base;
  const JacobianPoint point = point_name == "wrist" ? JacobianPoint::wrist : JacobianPoint::tool;
  const Matrix6 J = geometric_jacobian(p, q, point, frame);
  const double det = J.determinant();
  const double det_closed = jacobian_determinant(p, q);
  const SingularValueMeasures m = singular_value_measures(J);
  // The condition number is legitimately infinite at a singularity; the rest never is.
  require_finite_result(J, "J");
  require_finite_result(Eigen::Vector4d(det, det_closed, m.sigma_min, m.manipulability),
                        "det J, sigma_min or manipulability");

  if (s.json) {
    Json out;
    out["J"] = json_rows(J);
    out["det"] = det;
    out["det_closed_form"] = det_closed;
    out["sigma_min"] = m.sigma_min;
    out["manipulability"] = m.manipulability;
    out["condition_number"] = m.condition_number;  // null at a singularity (infinite)
    std::cout << dump_json(out);
    return 0;
  }
  std::cout << "geometric Jacobian (1.70)"
            << (point == JacobianPoint::tool ? " moved to the tool point (1.68)" : "") << ", point "
            << point_name << ", frame " << frame_name << ", l6 = " << format_double(p.tool_length_m)
            << " m\nq (rad): " << number_row(q) << "\n"
            << "J (rows vx vy vz wx wy wz, columns joints 1..6):\n";
  const char* rows[] = {"vx", "vy", "vz", "wx", "wy", "wz"};
  for (int r = 0; r < 6; ++r)
    std::cout << "  " << rows[r] << "  " << number_row(J.row(r).transpose()) << "\n";
  std::cout << "det J:              " << number(det) << "\n"
            << "det J, closed form: " << number(det_closed) << "\n"
            << "sigma_min:          " << number(m.sigma_min) << "\n"
            << "manipulability:     " << number(m.manipulability) << "\n"
            << "condition number:   " << number(m.condition_number) << "\n";
  return 0;
}

}  // namespace

Command jac_command() { return make_command("jac", kHelp, declare_jac_options, run_jac); }

}  // namespace puma::cli

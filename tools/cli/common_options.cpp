#include "common_options.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "puma560/output/printable.hpp"

namespace puma::cli {

CLI::Option* add_model_option(CommandOptions& options, std::optional<std::string>& file) {
  return add_text_option(
      options, "--model", "FILE",
      "read the model data from FILE (format puma560-model/1, like\n"
      "lib/puma560/model/puma560_akb.json; a regular file of at most 16 MiB, each\n"
      "key known and given once) instead of the embedded model",
      file);
}

CLI::Option* add_tool_option(CommandOptions& options, std::optional<double>& tool_length_m) {
  return options.value(
      "--tool", "L6",
      "tool length l6 in metres along z6, (1.9), within [-5, 5] as in a\n"
      "model file; default: the model's tool_length_m (0 in the embedded model)",
      [&tool_length_m](const std::string& text) {
        const double l6_m = parse_finite(text, "--tool");
        // The range a model file accepts for tool_length_m: a 1e308 m tool
        // overflows det J.
        if (std::abs(l6_m) > kMaxToolLength_m)
          throw UsageError("--tool: expected a length in [-5, 5] m, got " + printable(text));
        tool_length_m = l6_m;
      });
}

CLI::Option* add_json_option(CommandOptions& options, bool& json) {
  return options.flag("--json", "print JSON (17 significant digits) instead of a table", json);
}

CLI::Option* add_deg_option(CommandOptions& options, const std::string& applies_to, bool& deg) {
  return options.flag(
      "--deg", applies_to + " is given in degrees; every output angle stays in\nradians", deg);
}

CLI::Option* add_joint_vector_option(CommandOptions& options, const std::string& name,
                                     const std::string& metavar, const std::string& what,
                                     std::vector<double>& angles) {
  return add_numbers_option(options, name, metavar,
                            what + ": 6 joint angles q1..q6, radians (degrees with --deg)", kDof,
                            angles);
}

void add_configuration_options(CommandOptions& options, ConfigurationSettings& at) {
  add_joint_vector_option(options, "--q", "Q", "joint configuration", at.q)->required();
  add_deg_option(options, "Q", at.deg);
  add_tool_option(options, at.tool_length_m);
}

CLI::Option* add_out_option(CommandOptions& options, const std::string& help,
                            std::optional<std::string>& dir) {
  return add_text_option(options, "--out", "DIR", help, dir);
}

Model model_from_file(const std::optional<std::string>& file) {
  return file ? load_model_file(*file) : default_model();
}

KinematicParameters kinematics_with_tool(const Model& model,
                                         const std::optional<double>& tool_length_m) {
  return tool_length_m ? kinematic_parameters(model, *tool_length_m) : kinematic_parameters(model);
}

JointVector joint_vector(const std::vector<double>& given, bool deg) {
  const double scale = deg ? std::numbers::pi / 180.0 : 1.0;
  JointVector q;
  for (int i = 0; i < kDof; ++i) q[i] = given.at(i) * scale;
  return q;
}

void require_finite_result(const Eigen::Ref<const Eigen::MatrixXd>& value,
                           const std::string& what) {
  if (!value.allFinite())
    throw UsageError("the result " + what +
                     " is not finite: the inputs are beyond the range of double arithmetic");
}

void create_out_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw UsageError("--out: cannot create the directory '" + printable(dir) + "'" +
                     (ec ? ": " + ec.message() : ""));
}

}  // namespace puma::cli

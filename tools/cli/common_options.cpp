#include "common_options.hpp"

#include <cmath>
#include <filesystem>
#include <numbers>

#include "puma560/output/printable.hpp"

namespace puma::cli {

OptionSpec model_option() {
  return {"--model", OptionKind::value, "FILE",
          "read the model data from FILE (format puma560-model/1, like\n"
          "lib/puma560/model/puma560_akb.json; a regular file of at most 16 MiB, each\n"
          "key known and given once) instead of the embedded model"};
}

OptionSpec tool_option() {
  return {"--tool", OptionKind::value, "L6",
          "tool length l6 in metres along z6, (1.9), within [-5, 5] as in a\n"
          "model file; default: the model's tool_length_m (0 in the embedded model)"};
}

OptionSpec json_option() {
  return {"--json", OptionKind::flag, "", "print JSON (17 significant digits) instead of a table"};
}

OptionSpec deg_option(const std::string& applies_to) {
  return {"--deg", OptionKind::flag, "",
          applies_to + " is given in degrees; every output angle stays in\nradians"};
}

OptionSpec joint_vector_option(const std::string& name, const std::string& metavar,
                               const std::string& what, bool required) {
  return {name, OptionKind::numbers, metavar,
          what + ": 6 joint angles q1..q6, radians (degrees with --deg)", required};
}

Model model_from_args(const ParsedArgs& args) {
  if (const std::string* path = args.value("--model")) return load_model_file(*path);
  return default_model();
}

KinematicParameters kinematics_from_args(const Model& model, const ParsedArgs& args) {
  if (const std::string* l6 = args.value("--tool")) {
    const double l6_m = parse_finite(*l6, "--tool");
    // The range a model file accepts for tool_length_m: a 1e308 m tool overflows det J.
    if (std::abs(l6_m) > kMaxToolLength_m)
      throw UsageError("--tool: expected a length in [-5, 5] m, got " + *l6);
    return kinematic_parameters(model, l6_m);
  }
  return kinematic_parameters(model);
}

void require_finite_result(const Eigen::Ref<const Eigen::MatrixXd>& value,
                           const std::string& what) {
  if (!value.allFinite())
    throw UsageError("the result " + what +
                     " is not finite: the inputs are beyond the range of double arithmetic");
}

JointVector joint_vector_from_args(const ParsedArgs& args, const std::string& name) {
  const std::vector<double> v = parse_numbers(required(args, name), kDof, name);
  const double scale = args.has("--deg") ? std::numbers::pi / 180.0 : 1.0;
  JointVector q;
  for (int i = 0; i < kDof; ++i) q[i] = v[i] * scale;
  return q;
}

void create_out_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec || !std::filesystem::is_directory(dir))
    throw UsageError("--out: cannot create the directory '" + printable(dir) + "'" +
                     (ec ? ": " + ec.message() : ""));
}

std::string vector_syntax_note() {
  return "Vectors are numbers separated by commas and/or spaces: --q 0,0.1,0.2,0,0,0 or\n"
         "--q \"0 0.1 0.2 0 0 0\" or --q 0 0.1 0.2 0 0 0. NaN, Inf, garbage or a wrong count\n"
         "is an error.";
}

std::string exit_code_note() {
  return "Exit status: 0 when the computation ran; 2 on bad usage or bad input (message on\n"
         "stderr), including an unreadable or invalid --model file.";
}

}  // namespace puma::cli

// Options several subcommands share, each defined once here (name, metavar, help, range) and
// added to a command by one call: --model, --tool, --json, --deg, a joint vector (--q,
// --seed) and --out; and the readers that turn their settings into library inputs.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>

#include "options.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"
#include "puma560/model/model.hpp"
#include "typed_options.hpp"

namespace puma::cli {

// The largest |--tool| accepted, m: the range of tool_length_m in a model file.
inline constexpr double kMaxToolLength_m = 5.0;

// --model FILE: the model data file (default: the embedded model).
CLI::Option* add_model_option(CommandOptions& options, std::optional<std::string>& file);
// --tool L6: the tool length l6 in m, within [-5, 5] (default: the model's).
CLI::Option* add_tool_option(CommandOptions& options, std::optional<double>& tool_length_m);
// --json: print JSON instead of a table.
CLI::Option* add_json_option(CommandOptions& options, bool& json);
// --deg: `applies_to` ("Q", "the --seed") is in degrees.
CLI::Option* add_deg_option(CommandOptions& options, const std::string& applies_to, bool& deg);
// --name METAVAR: 6 joint angles, "<what>: 6 joint angles q1..q6, radians (degrees with
// --deg)"; joint_vector() converts them.
CLI::Option* add_joint_vector_option(CommandOptions& options, const std::string& name,
                                     const std::string& metavar, const std::string& what,
                                     std::vector<double>& angles);
// The configuration a command evaluates the arm at (fk, jac): --q, --deg and --tool.
struct ConfigurationSettings {
  std::vector<double> q;  // as given: radians, or degrees with --deg
  bool deg = false;
  std::optional<double> tool_length_m;
};
// Adds --q Q (the joint configuration, required), --deg and --tool.
void add_configuration_options(CommandOptions& options, ConfigurationSettings& at);
// --out DIR: a folder the command writes into (create_out_directory).
CLI::Option* add_out_option(CommandOptions& options, const std::string& help,
                            std::optional<std::string>& dir);

// The --model file (load_model_file: throws ModelError naming the file and key), or the
// embedded model.
Model model_from_file(const std::optional<std::string>& file);

// kinematic_parameters(model[, --tool]); throws ModelError when the DH table lacks the
// PUMA 560 structure.
KinematicParameters kinematics_with_tool(const Model& model,
                                         const std::optional<double>& tool_length_m);

// Six numbers of a joint-vector option, in radians (converted from degrees when `deg`).
JointVector joint_vector(const std::vector<double>& given, bool deg);

// Throws UsageError (exit 2) naming `what` when an entry of a computed result is NaN or
// infinite: finite inputs that overflow (q_dot = 1e200) must not print NaN with exit 0.
void require_finite_result(const Eigen::Ref<const Eigen::MatrixXd>& value, const std::string& what);

// Creates the --out folder `dir` (and its parents); UsageError "--out: cannot create the
// directory '<dir>': <why>" when that fails or `dir` is not a folder.
void create_out_directory(const std::string& dir);

// Paragraphs shared by the help of the commands: the vector syntax and the exit codes.
inline constexpr std::string_view kVectorSyntaxNote =
    R"(Vectors are numbers separated by commas and/or spaces: --q 0,0.1,0.2,0,0,0 or
--q "0 0.1 0.2 0 0 0" or --q 0 0.1 0.2 0 0 0. NaN, Inf, garbage or a wrong count
is an error.)";
inline constexpr std::string_view kExitCodeNote =
    R"(Exit status: 0 when the computation ran; 2 on bad usage or bad input (message on
stderr), including an unreadable or invalid --model file.)";

}  // namespace puma::cli

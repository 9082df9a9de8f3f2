// Options several subcommands share (--model, --tool, --deg, --json) and the readers that
// turn them into library inputs.
#pragma once

#include <string>

#include <Eigen/Core>

#include "args.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"
#include "puma560/model/model.hpp"

namespace puma::cli {

OptionSpec model_option();
OptionSpec tool_option();
OptionSpec json_option();
OptionSpec deg_option(const std::string& applies_to);
OptionSpec joint_vector_option(const std::string& name, const std::string& metavar,
                               const std::string& what, bool required);

// The --model file (load_model_file: throws ModelError naming the file and key), or the
// embedded model.
Model model_from_args(const ParsedArgs& args);

// kinematic_parameters(model[, --tool]); throws ModelError when the DH table lacks the
// PUMA 560 structure, UsageError for a bad --tool.
KinematicParameters kinematics_from_args(const Model& model, const ParsedArgs& args);

// The largest |--tool| accepted, m: the range of tool_length_m in a model file.
inline constexpr double kMaxToolLength_m = 5.0;

// Throws UsageError (exit 2) naming `what` when an entry of a computed result is NaN or
// infinite: finite inputs that overflow (q_dot = 1e200) must not print NaN with exit 0.
void require_finite_result(const Eigen::Ref<const Eigen::MatrixXd>& value, const std::string& what);

// Six joint angles from option `name`, in radians (converted from degrees when --deg).
JointVector joint_vector_from_args(const ParsedArgs& args, const std::string& name);

// Creates the --out folder `dir` (and its parents); UsageError "--out: cannot create the
// directory '<dir>': <why>" when that fails or `dir` is not a folder.
void create_out_directory(const std::string& dir);

// Text shared by the help of the commands: the vector syntax and the exit codes.
std::string vector_syntax_note();
std::string exit_code_note();

}  // namespace puma::cli

// The PUMA 560 model data: modified-DH table, tool, inertial and motor parameters,
// joint and torque limits. Loaded from one JSON data file (lib/puma560/model/puma560_akb.json,
// embedded at build time) and validated once; everything downstream reads this struct.
#pragma once

#include <array>
#include <map>
#include <stdexcept>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "puma560/model/build_info.hpp"  // the data's provenance travels with the model

namespace puma {

inline constexpr int kDof = 6;
using JointVector = Eigen::Matrix<double, kDof, 1>;

// One row of Table 1.1: T(i-1,i) = RotX(alpha_{i-1}) TransX(a_{i-1}) RotZ(theta_i) TransZ(d_i).
struct DhRow {
  double alpha_prev_rad = 0;  // alpha_{i-1}
  double a_prev_m = 0;        // a_{i-1}
  double d_m = 0;             // d_i
};

// Rigid-body parameters of link i, in the axes of modified-DH frame i.
struct LinkInertia {
  double mass_kg = 0;
  Eigen::Vector3d com_m = Eigen::Vector3d::Zero();              // r_i, frame i
  Eigen::Matrix3d inertia_com_kg_m2 = Eigen::Matrix3d::Zero();  // about the COM, frame-i axes
};

// Motor and transmission of joint i. Friction is motor-referenced (see the data file's sources).
struct Motor {
  double inertia_kg_m2 = 0;                  // Jm (motor side)
  double gear_ratio = 1;                     // G: q_motor = G q_link
  double viscous_friction_N_m_s_rad = 0;     // B (motor side)
  double coulomb_friction_positive_N_m = 0;  // |Tc| for positive velocity (motor side)
  double coulomb_friction_negative_N_m = 0;  // |Tc| for negative velocity (motor side)
};

struct Joint {
  std::string name;
  DhRow dh;
  double lower_limit_rad = 0;
  double upper_limit_rad = 0;
  double torque_limit_N_m = 0;  // link side
  LinkInertia link;
  Motor motor;
  // Stribeck term of (1.80), link side: amplitude and velocity scale. The sources give
  // none for the PUMA 560; the data file sets 0 and says so.
  double friction_stribeck_N_m = 0;
  double friction_stribeck_velocity_rad_s = 0.01;
};

struct Model {
  std::string name;
  std::string origin;  // the file it was read from, or "<embedded puma560_akb.json>"
  std::map<std::string, std::string> sources;  // provenance of each group of numbers
  std::array<Joint, kDof> joints;
  double tool_length_m = 0;    // l6 of (1.9): frame E is frame 6 translated by l6 along z6
  double gravity_m_s2 = 9.81;  // |g|, acting along -z0

  JointVector lower_limits_rad() const;
  JointVector upper_limits_rad() const;
  JointVector torque_limits_N_m() const;
};

// Thrown for every problem with a model data file; the message names the file, the key
// and what was expected.
class ModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Parses and validates model JSON text. `origin` names the source in error messages.
// Every key at every level must be one the loader reads (an unknown key is an error, as is
// a key given twice, a NUL byte or nesting deeper than 64 levels: lib/puma560/io/strict_json.hpp);
// the optional "units" object, when present, must state the units the loader reads.
// Throws ModelError.
Model parse_model(std::string_view json_text, std::string_view origin);

// Reads, parses and validates a model data file. Throws ModelError (also when the file
// cannot be read, is not a regular file, e.g. a directory, a FIFO or /dev/zero, or is larger
// than 16 MiB: lib/puma560/io/data_file.hpp).
Model load_model_file(const std::string& path);

// The model embedded at build time from lib/puma560/model/puma560_akb.json (parsed once).
const Model& default_model();

// The embedded JSON text itself (for `puma check-dh`, reports and tests).
std::string_view embedded_model_json();

// Named poses of SPEC.md.
JointVector qz();        // all zero
JointVector qr();        // (0, -pi/2, pi/2, 0, 0, 0): arm up
JointVector qstretch();  // (0, 0, pi/2, 0, 0, 0): arm stretched along x0

}  // namespace puma

#include "puma560/model/model.hpp"

#include <array>
#include <cmath>
#include <numbers>
#include <utility>

#include <Eigen/Eigenvalues>
#include <nlohmann/json.hpp>

#include "puma560/io/data_file.hpp"
#include "puma560/io/json_reader.hpp"
#include "puma560/io/strict_json.hpp"

namespace puma {

namespace {

using nlohmann::json;

constexpr double kDegToRad = std::numbers::pi / 180.0;

using Reader = io::JsonReader<ModelError>;

// Plausibility bounds: wide enough for any real arm of this size, tight enough to catch
// unit slips (mm for m, degrees for radians) and sign slips where a sign is physical.
constexpr double kMaxLength_m = 5.0;
constexpr double kMaxMass_kg = 500.0;
constexpr double kMaxInertia_kg_m2 = 100.0;
constexpr double kMaxMotorInertia_kg_m2 = 1.0;
constexpr double kMaxGearRatio = 1000.0;
constexpr double kMaxTorque_N_m = 10000.0;
constexpr double kMaxLimit_deg = 360.0;

// The units the loader reads the numbers in. The file may state them ("units"); a stated unit
// must be this one (a file saying "length": "mm" would otherwise be read as metres).
constexpr std::array<std::pair<std::string_view, std::string_view>, 7> kUnits = {{
    {"length", "m"},
    {"angle_in_file", "deg"},
    {"mass", "kg"},
    {"inertia", "kg m^2"},
    {"torque", "N m"},
    {"viscous_friction", "N m s/rad"},
    {"gravity", "m/s^2"},
}};

void read_units(const Reader& r, const json& units) {
  r.only(units, "units",
         {"length", "angle_in_file", "mass", "inertia", "torque", "viscous_friction", "gravity"});
  for (const auto& [name, unit] : kUnits) {
    if (!units.contains(std::string(name))) continue;
    const std::string stated = r.text(units, "units", std::string(name));
    if (stated != unit)
      r.fail("units." + std::string(name), "expected \"" + std::string(unit) +
                                               "\" (the unit the loader reads), got \"" + stated +
                                               "\"");
  }
}

Joint read_joint(const Reader& r, const json& j, const std::string& key) {
  r.only(j, key, {"name", "dh", "limits_deg", "torque_limit_N_m", "link", "motor", "stribeck"});
  Joint out;
  out.name = r.text(j, key, "name");

  const json& dh = r.child(j, key, "dh");
  const std::string dh_key = Reader::join(key, "dh");
  r.only(dh, dh_key, {"alpha_prev_deg", "a_prev_m", "d_m"});
  out.dh.alpha_prev_rad = r.number(dh, dh_key, "alpha_prev_deg", -180, 180) * kDegToRad;
  out.dh.a_prev_m = r.number(dh, dh_key, "a_prev_m", -kMaxLength_m, kMaxLength_m);
  out.dh.d_m = r.number(dh, dh_key, "d_m", -kMaxLength_m, kMaxLength_m);

  const json& lim = r.child(j, key, "limits_deg");
  const std::string lim_key = Reader::join(key, "limits_deg");
  if (!lim.is_array() || lim.size() != 2)
    r.fail(lim_key, "expected an array [lower, upper] of 2 numbers in degrees");
  const double lo = r.number_value(lim[0], lim_key + "[0]", -kMaxLimit_deg, kMaxLimit_deg);
  const double hi = r.number_value(lim[1], lim_key + "[1]", -kMaxLimit_deg, kMaxLimit_deg);
  if (!(lo < hi)) r.fail(lim_key, "expected lower < upper");
  out.lower_limit_rad = lo * kDegToRad;
  out.upper_limit_rad = hi * kDegToRad;

  out.torque_limit_N_m = r.number(j, key, "torque_limit_N_m", 1e-6, kMaxTorque_N_m);

  const json& link = r.child(j, key, "link");
  const std::string link_key = Reader::join(key, "link");
  r.only(link, link_key, {"mass_kg", "com_m", "inertia_com_kg_m2"});
  out.link.mass_kg = r.number(link, link_key, "mass_kg", 0, kMaxMass_kg);
  out.link.com_m = r.vector3(link, link_key, "com_m", -kMaxLength_m, kMaxLength_m);
  const json& inertia = r.child(link, link_key, "inertia_com_kg_m2");
  const std::string in_key = Reader::join(link_key, "inertia_com_kg_m2");
  r.only(inertia, in_key, {"xx", "yy", "zz", "xy", "xz", "yz"});
  const double ixx = r.number(inertia, in_key, "xx", 0, kMaxInertia_kg_m2);
  const double iyy = r.number(inertia, in_key, "yy", 0, kMaxInertia_kg_m2);
  const double izz = r.number(inertia, in_key, "zz", 0, kMaxInertia_kg_m2);
  const double ixy = r.number(inertia, in_key, "xy", -kMaxInertia_kg_m2, kMaxInertia_kg_m2);
  const double ixz = r.number(inertia, in_key, "xz", -kMaxInertia_kg_m2, kMaxInertia_kg_m2);
  const double iyz = r.number(inertia, in_key, "yz", -kMaxInertia_kg_m2, kMaxInertia_kg_m2);
  out.link.inertia_com_kg_m2 << ixx, ixy, ixz, ixy, iyy, iyz, ixz, iyz, izz;
  // A tensor with negative eigenvalues is no inertia. (The triangle inequality is not
  // required: AKB lump link 1 into Izz = 0.35 with Ixx = Iyy = 0.)
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(out.link.inertia_com_kg_m2);
  if (eig.eigenvalues().minCoeff() < -1e-12)
    r.fail(in_key, "expected a positive semi-definite inertia tensor");

  const json& motor = r.child(j, key, "motor");
  const std::string m_key = Reader::join(key, "motor");
  r.only(motor, m_key,
         {"inertia_kg_m2", "gear_ratio", "viscous_friction_N_m_s_rad",
          "coulomb_friction_positive_N_m", "coulomb_friction_negative_N_m"});
  out.motor.inertia_kg_m2 = r.number(motor, m_key, "inertia_kg_m2", 0, kMaxMotorInertia_kg_m2);
  out.motor.gear_ratio = r.number(motor, m_key, "gear_ratio", -kMaxGearRatio, kMaxGearRatio);
  if (std::abs(out.motor.gear_ratio) < 1e-6)
    r.fail(Reader::join(m_key, "gear_ratio"), "expected a non-zero gear ratio");
  out.motor.viscous_friction_N_m_s_rad =
      r.number(motor, m_key, "viscous_friction_N_m_s_rad", 0, 100);
  out.motor.coulomb_friction_positive_N_m =
      r.number(motor, m_key, "coulomb_friction_positive_N_m", 0, 100);
  out.motor.coulomb_friction_negative_N_m =
      r.number(motor, m_key, "coulomb_friction_negative_N_m", 0, 100);

  const json& stribeck = r.child(j, key, "stribeck");
  const std::string s_key = Reader::join(key, "stribeck");
  r.only(stribeck, s_key, {"amplitude_N_m", "velocity_rad_s"});
  out.friction_stribeck_N_m = r.number(stribeck, s_key, "amplitude_N_m", 0, kMaxTorque_N_m);
  out.friction_stribeck_velocity_rad_s = r.number(stribeck, s_key, "velocity_rad_s", 1e-6, 100);
  return out;
}

}  // namespace

Model parse_model(std::string_view json_text, std::string_view origin) {
  const Reader r{std::string(origin)};
  const json root = io::parse_strict_json<ModelError>(json_text, std::string(origin));
  if (!root.is_object()) r.fail("(top level)", "expected a JSON object");
  // Every key is known at every level: a key the loader does not read ("theta_offset_deg",
  // "payload_kg") would otherwise pass and change nothing.
  r.only(root, "",
         {"format", "name", "units", "sources", "gravity_m_s2", "tool_length_m", "joints"});

  Model m;
  m.origin = std::string(origin);
  const std::string format = r.text(root, "", "format");
  if (format != "puma560-model/1")
    r.fail("format", "expected \"puma560-model/1\", got \"" + format + "\"");
  m.name = r.text(root, "", "name");

  if (root.contains("units")) read_units(r, r.child(root, "", "units"));

  const json& sources = r.child(root, "", "sources");
  if (!sources.is_object()) r.fail("sources", "expected an object of strings");
  r.only(sources, "sources",
         {"dh", "inertial", "motor", "friction", "stribeck", "joint_limits", "torque_limits"});
  for (const char* required :
       {"dh", "inertial", "motor", "friction", "stribeck", "joint_limits", "torque_limits"})
    m.sources[required] = r.text(sources, "sources", required);

  m.gravity_m_s2 = r.number(root, "", "gravity_m_s2", 0, 100);
  m.tool_length_m = r.number(root, "", "tool_length_m", -kMaxLength_m, kMaxLength_m);

  const json& joints = r.child(root, "", "joints");
  if (!joints.is_array() || joints.size() != kDof)
    r.fail("joints", "expected an array of exactly 6 joints");
  for (int i = 0; i < kDof; ++i)
    m.joints[i] = read_joint(r, joints[i], "joints[" + std::to_string(i) + "]");
  return m;
}

Model load_model_file(const std::string& path) {
  return parse_model(io::read_data_file<ModelError>(path, io::kMaxDataFileBytes, "model data file"),
                     path);
}

const Model& default_model() {
  static const Model model = parse_model(embedded_model_json(), "<embedded puma560_akb.json>");
  return model;
}

JointVector Model::lower_limits_rad() const {
  JointVector v;
  for (int i = 0; i < kDof; ++i) v[i] = joints[i].lower_limit_rad;
  return v;
}
JointVector Model::upper_limits_rad() const {
  JointVector v;
  for (int i = 0; i < kDof; ++i) v[i] = joints[i].upper_limit_rad;
  return v;
}
JointVector Model::torque_limits_N_m() const {
  JointVector v;
  for (int i = 0; i < kDof; ++i) v[i] = joints[i].torque_limit_N_m;
  return v;
}

JointVector qz() { return JointVector::Zero(); }
JointVector qr() {
  JointVector q = JointVector::Zero();
  q[1] = -std::numbers::pi / 2;
  q[2] = std::numbers::pi / 2;
  return q;
}
JointVector qstretch() {
  JointVector q = JointVector::Zero();
  q[2] = std::numbers::pi / 2;
  return q;
}

}  // namespace puma

// Typed from the sources listed in reference_values.hpp. Every number here was read from
// the thesis' Table 1.1 (DH) and from Corke's mdl_puma560akb / mdl_puma560 listings (AKB 1986
// inertial parameters, motor inertias and gear ratios, friction); a change in the shipped
// data file therefore shows up as a difference from this table.
#include "puma560/model_check/reference_values.hpp"

#include <array>

namespace puma {

namespace {

struct ReferenceJoint {
  const char* name;
  double alpha_prev_deg, a_prev_m, d_m;     // Table 1.1
  double limit_lower_deg, limit_upper_deg;  // Wang & Chen 1991, frames of Table 1.1
  double torque_limit_N_m;                  // link side
  double mass_kg;                           // AKB 1986
  std::array<double, 3> com_m;              // frame i
  std::array<double, 6> inertia_com_kg_m2;  // xx, yy, zz, xy, xz, yz about the COM
  double motor_inertia_kg_m2, gear_ratio;   // AKB 1986 (Corke)
  double viscous_N_m_s_rad, coulomb_positive_N_m, coulomb_negative_N_m;  // motor side
  double stribeck_amplitude_N_m, stribeck_velocity_rad_s;                // none published: 0, 0.01
};

// clang-format off
constexpr std::array<ReferenceJoint, 6> kJoints = {{
  {"waist",      0,   0,       0,      -160, 160, 97.6,
   0,    {0, 0, 0},          {0,      0,      0.35,  0, 0, 0},
   291e-6, -62.6111, 1.48e-3,  0.395,   0.435,   0, 0.01},
  {"shoulder",  -90,  0,       0.2435, -225,  45, 186.4,
   17.4, {0.068, 0.006, -0.016}, {0.13, 0.524,  0.539, 0, 0, 0},
   409e-6, 107.815,  0.817e-3, 0.126,   0.071,   0, 0.01},
  {"elbow",      0,   0.4318, -0.0934,  -45, 225, 89.4,
   4.8,  {0, -0.07, 0.014},  {0.066,  0.0125, 0.066, 0, 0, 0},
   299e-6, -53.7063, 1.38e-3,  0.132,   0.105,   0, 0.01},
  {"wrist_roll", 90, -0.0203,  0.4331, -110, 170, 24.2,
   0.82, {0, 0, -0.019},     {1.8e-3, 1.8e-3, 1.3e-3, 0, 0, 0},
   35e-6,  76.0364,  71.2e-6,  11.2e-3, 16.9e-3, 0, 0.01},
  {"wrist_bend", -90, 0,       0,      -100, 100, 20.1,
   0.34, {0, 0, 0},          {0.3e-3, 0.3e-3, 0.4e-3, 0, 0, 0},
   35e-6,  71.923,   82.6e-6,  9.26e-3, 14.5e-3, 0, 0.01},
  {"flange",     90,  0,       0,      -266, 266, 21.3,
   0.09, {0, 0, 0.032},      {0.15e-3, 0.15e-3, 0.04e-3, 0, 0, 0},
   35e-6,  76.686,   36.7e-6,  3.96e-3, 10.5e-3, 0, 0.01},
}};
// clang-format on

constexpr double kGravity_m_s2 = 9.81;
constexpr double kToolLength_m = 0.0;

// The data file's key of each scalar field of a joint (after "joints[i]."), in file order: the
// DH row, limits and link mass, then (after the link's COM and inertia arrays) the motor.
struct FieldKey {
  const char* key;
  double ReferenceJoint::*value;
};
constexpr std::array<FieldKey, 14> kScalarKeys = {{
    {"dh.alpha_prev_deg", &ReferenceJoint::alpha_prev_deg},
    {"dh.a_prev_m", &ReferenceJoint::a_prev_m},
    {"dh.d_m", &ReferenceJoint::d_m},
    {"limits_deg[0]", &ReferenceJoint::limit_lower_deg},
    {"limits_deg[1]", &ReferenceJoint::limit_upper_deg},
    {"torque_limit_N_m", &ReferenceJoint::torque_limit_N_m},
    {"link.mass_kg", &ReferenceJoint::mass_kg},
    {"motor.inertia_kg_m2", &ReferenceJoint::motor_inertia_kg_m2},
    {"motor.gear_ratio", &ReferenceJoint::gear_ratio},
    {"motor.viscous_friction_N_m_s_rad", &ReferenceJoint::viscous_N_m_s_rad},
    {"motor.coulomb_friction_positive_N_m", &ReferenceJoint::coulomb_positive_N_m},
    {"motor.coulomb_friction_negative_N_m", &ReferenceJoint::coulomb_negative_N_m},
    {"stribeck.amplitude_N_m", &ReferenceJoint::stribeck_amplitude_N_m},
    {"stribeck.velocity_rad_s", &ReferenceJoint::stribeck_velocity_rad_s},
}};
// The link's arrays stand between "link.mass_kg" and the motor's keys.
constexpr std::size_t kScalarsBeforeArrays = 7;

DataEntries make_entries() {
  DataEntries e;
  e.push_back({"gravity_m_s2", kGravity_m_s2});
  e.push_back({"tool_length_m", kToolLength_m});
  static constexpr std::array<const char*, 6> kInertiaKeys = {"xx", "yy", "zz", "xy", "xz", "yz"};
  static constexpr std::array<const char*, 3> kAxes = {"0", "1", "2"};
  for (std::size_t i = 0; i < kJoints.size(); ++i) {
    const ReferenceJoint& j = kJoints[i];
    const std::string p = "joints[" + std::to_string(i) + "].";
    const auto scalars = [&](std::size_t from, std::size_t to) {
      for (std::size_t k = from; k < to; ++k)
        e.push_back({p + kScalarKeys[k].key, j.*kScalarKeys[k].value});
    };
    scalars(0, kScalarsBeforeArrays);
    for (std::size_t k = 0; k < 3; ++k)
      e.push_back({p + "link.com_m[" + kAxes[k] + "]", j.com_m[k]});
    for (std::size_t k = 0; k < 6; ++k)
      e.push_back({p + "link.inertia_com_kg_m2." + kInertiaKeys[k], j.inertia_com_kg_m2[k]});
    scalars(kScalarsBeforeArrays, kScalarKeys.size());
  }
  return e;
}

}  // namespace

const DataEntries& reference_entries() {
  static const DataEntries entries = make_entries();
  return entries;
}

std::string reference_description() {
  return "built-in reference: thesis Table 1.1 (DH), Armstrong-Khatib-Burdick 1986 inertial "
         "and motor parameters and friction as tabulated by Corke (mdl_puma560akb, "
         "mdl_puma560)";
}

}  // namespace puma

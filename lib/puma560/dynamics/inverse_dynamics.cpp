#include "puma560/dynamics/inverse_dynamics.hpp"

#include <stdexcept>
#include <string>

#include "puma560/dynamics/friction.hpp"
#include "puma560/dynamics/link_recursion.hpp"

namespace puma {

namespace {

// Outward recursion, then the inward one (Craig 6.49-6.53), plus the rotor inertia and
// friction terms when asked for.
JointVector newton_euler(const DynamicModel& dm, const JointVector& q, const JointVector& qd,
                         const JointVector& qdd, double gravity, const ToolWrench* F_e,
                         bool with_rotor_and_friction) {
  const detail::ChainMotion motion = detail::outward_recursion(dm, q, qd, qdd, gravity);
  // Wrench applied by link i+1 on link i, frame i+1 (starts as the tool's load on link 6).
  Eigen::Vector3d f = Eigen::Vector3d::Zero(), n = Eigen::Vector3d::Zero();
  if (F_e) {
    // Express F_e in frame 6, about O_6: the tool point is (0, 0, l6) in frame 6.
    Eigen::Matrix3d R_06 = Eigen::Matrix3d::Identity();
    for (int i = 0; i < kDof; ++i) R_06 = R_06 * motion[i].R_prev;
    f = R_06.transpose() * F_e->head<3>();
    n = R_06.transpose() * F_e->tail<3>() +
        Eigen::Vector3d(0, 0, dm.kinematics.tool_length_m).cross(f);
  }
  JointVector tau;
  Eigen::Matrix3d R_next = Eigen::Matrix3d::Identity();  // R_{i,i+1}
  Eigen::Vector3d p_next = Eigen::Vector3d::Zero();      // O_{i+1} in frame i
  for (int i = kDof - 1; i >= 0; --i) {
    const detail::LinkMotion& L = motion[i];
    const LinkInertialParameters& s = dm.links[i];
    // Link wrench about O_i from the standard parameters (linear in m, h, I_O).
    const Eigen::Vector3d f_link = s.mass_kg * L.a + L.wd.cross(s.first_moment_kg_m) +
                                   L.w.cross(L.w.cross(s.first_moment_kg_m));
    const Eigen::Vector3d n_link = s.inertia_origin_kg_m2 * L.wd +
                                   L.w.cross(s.inertia_origin_kg_m2 * L.w) +
                                   s.first_moment_kg_m.cross(L.a);
    const Eigen::Vector3d f_child = R_next * f;
    n = n_link + R_next * n + p_next.cross(f_child);
    f = f_link + f_child;
    tau[i] = n.z();
    R_next = L.R_prev;
    p_next = L.p_prev;
  }
  if (with_rotor_and_friction) {
    if (dm.options.include_rotor_inertia) tau += dm.rotor_inertia_kg_m2.cwiseProduct(qdd);
    tau += friction_torque(dm, qd);
  }
  return tau;
}

}  // namespace

void require_finite(const JointVector& v, const char* what) {
  if (!v.allFinite()) throw std::invalid_argument(std::string(what) + " has a non-finite entry");
}

JointVector inverse_dynamics(const DynamicModel& dm, const JointVector& q, const JointVector& qd,
                             const JointVector& qdd) {
  require_finite(q, "q");
  require_finite(qd, "qd");
  require_finite(qdd, "qdd");
  return newton_euler(dm, q, qd, qdd, dm.gravity_m_s2, nullptr, true);
}

JointVector inverse_dynamics(const DynamicModel& dm, const JointVector& q, const JointVector& qd,
                             const JointVector& qdd, const ToolWrench& F_e) {
  require_finite(q, "q");
  require_finite(qd, "qd");
  require_finite(qdd, "qdd");
  if (!F_e.allFinite()) throw std::invalid_argument("tool wrench has a non-finite entry");
  return newton_euler(dm, q, qd, qdd, dm.gravity_m_s2, &F_e, true);
}

JointVector gravity_torque(const DynamicModel& dm, const JointVector& q) {
  require_finite(q, "q");
  return newton_euler(dm, q, JointVector::Zero(), JointVector::Zero(), dm.gravity_m_s2, nullptr,
                      false);
}

JointVector coriolis_centrifugal_torque(const DynamicModel& dm, const JointVector& q,
                                        const JointVector& qd) {
  require_finite(q, "q");
  require_finite(qd, "qd");
  return newton_euler(dm, q, qd, JointVector::Zero(), 0.0, nullptr, false);
}

}  // namespace puma

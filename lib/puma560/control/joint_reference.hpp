// Joint-space references q^d(t), q_dot^d(t), q_ddot^d(t) for the joint-space structures of
// chapter 2 (computed torque (2.21)-(2.22), decentralised PID (2.25)), all six joints
// (locked joints at their held value, zero rate).
#pragma once

#include <memory>

#include "puma560/dynamics/inverse_dynamics.hpp"

namespace puma {

struct JointReferenceSample {
  JointVector q_rad = JointVector::Zero();
  JointVector qd_rad_s = JointVector::Zero();
  JointVector qdd_rad_s2 = JointVector::Zero();
};

class JointReference {
 public:
  virtual ~JointReference() = default;
  virtual JointReferenceSample sample(double t_s) const = 0;
};

// q^d_j(t) = q0_j + amplitude_j (1 - cos(omega_j t)): starts at q0 at rest, smooth, with
// exact derivatives (tests: a fast motion where gravity, Coriolis and inertia all matter).
class CosineJointReference final : public JointReference {
 public:
  CosineJointReference(const JointVector& q0_rad, const JointVector& amplitude_rad,
                       const JointVector& omega_rad_s);
  JointReferenceSample sample(double t_s) const override;

 private:
  JointVector q0_, amplitude_, omega_;
};

// A constant configuration.
class HoldJointReference final : public JointReference {
 public:
  explicit HoldJointReference(const JointVector& q_rad) { s_.q_rad = q_rad; }
  JointReferenceSample sample(double /*t_s*/) const override { return s_; }

 private:
  JointReferenceSample s_;
};

}  // namespace puma

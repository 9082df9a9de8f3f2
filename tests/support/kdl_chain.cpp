#include "support/kdl_chain.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

namespace puma::testing {

namespace {

void require_finite_tool(double tool_length_m) {
  if (!std::isfinite(tool_length_m))
    throw std::invalid_argument("KDL chain: tool length l6 must be a finite number of metres");
}

// Link i's inertia with reference point and axes of modified-DH frame i. KDL's constructor
// takes the inertia about the COM and shifts it to the reference point itself.
KDL::RigidBodyInertia link_inertia_in_link_frame(const LinkInertia& link) {
  const Eigen::Matrix3d& I = link.inertia_com_kg_m2;
  const KDL::RotationalInertia I_com(I(0, 0), I(1, 1), I(2, 2), I(0, 1), I(0, 2), I(1, 2));
  const KDL::Vector com(link.com_m.x(), link.com_m.y(), link.com_m.z());
  return KDL::RigidBodyInertia(link.mass_kg, com, I_com);
}

// RotX(alpha) TransX(a): the part of the next row that precedes its joint rotation.
KDL::Frame twist_and_length(const DhRow& row) {
  return KDL::Frame(KDL::Rotation::RotX(row.alpha_prev_rad), KDL::Vector(row.a_prev_m, 0, 0));
}

KDL::Frame trans_z(double d) { return KDL::Frame(KDL::Vector(0, 0, d)); }

// A RotZ joint (scale 1, offset 0) with the rotor inertia when asked for, no damping or
// stiffness.
KDL::Joint rot_z_joint(const Model& model, int i, RotorInertia rotor) {
  const double inertia = rotor == RotorInertia::in_joints ? reflected_rotor_inertia(model)[i] : 0;
  return KDL::Joint("joint_" + std::to_string(i + 1), KDL::Joint::RotZ, 1, 0, inertia);
}

}  // namespace

JointVector reflected_rotor_inertia(const Model& model) {
  JointVector Ia;
  for (int i = 0; i < kDof; ++i) {
    const Motor& m = model.joints[i].motor;
    Ia[i] = m.inertia_kg_m2 * m.gear_ratio * m.gear_ratio;
  }
  return Ia;
}

KDL::Chain make_oracle_chain(const Model& model, double tool_length_m, RotorInertia rotor) {
  require_finite_tool(tool_length_m);
  KDL::Chain chain;
  for (int i = 0; i < kDof; ++i) {
    const Joint& joint = model.joints[i];
    const std::string n = std::to_string(i + 1);
    chain.addSegment(KDL::Segment("fixed_" + n, KDL::Joint("fixed_" + n, KDL::Joint::None),
                                  twist_and_length(joint.dh) * trans_z(joint.dh.d_m)));
    chain.addSegment(KDL::Segment("link_" + n, rot_z_joint(model, i, rotor), KDL::Frame::Identity(),
                                  link_inertia_in_link_frame(joint.link)));
  }
  chain.addSegment(
      KDL::Segment("tool", KDL::Joint("tool", KDL::Joint::None), trans_z(tool_length_m)));
  return chain;
}

KDL::Chain make_fast_chain(const Model& model, double tool_length_m, RotorInertia rotor) {
  require_finite_tool(tool_length_m);
  const DhRow& first = model.joints[0].dh;
  if (first.alpha_prev_rad != 0 || first.a_prev_m != 0)
    throw std::invalid_argument(
        "make_fast_chain: the chain base is frame 0 only when alpha_0 = a_0 = 0 (joint 1 has "
        "alpha_prev = " +
        std::to_string(first.alpha_prev_rad) + " rad, a_prev = " + std::to_string(first.a_prev_m) +
        " m)");
  KDL::Chain chain;
  for (int i = 0; i < kDof; ++i) {
    const Joint& joint = model.joints[i];
    // X_iT: the segment tip T seen from modified-DH frame i.
    const KDL::Frame X_iT =
        i + 1 < kDof ? twist_and_length(model.joints[i + 1].dh) : trans_z(tool_length_m);
    const KDL::Frame f_tip = trans_z(joint.dh.d_m) * X_iT;
    // The inertia expressed in the tip frame: I_T = X_Ti * I_i.
    const KDL::RigidBodyInertia I_T = X_iT.Inverse() * link_inertia_in_link_frame(joint.link);
    const std::string n = std::to_string(i + 1);
    chain.addSegment(KDL::Segment("link_" + n, rot_z_joint(model, i, rotor), f_tip, I_T));
  }
  return chain;
}

KDL::JntArray to_kdl(const JointVector& q_rad) {
  KDL::JntArray q(kDof);
  q.data = q_rad;
  return q;
}

KDL::Frame to_kdl(const Pose& X) {
  const auto& m = X.matrix();
  return KDL::Frame(KDL::Rotation(m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1), m(1, 2), m(2, 0),
                                  m(2, 1), m(2, 2)),
                    KDL::Vector(m(0, 3), m(1, 3), m(2, 3)));
}

JointVector from_kdl(const KDL::JntArray& q_rad) {
  if (q_rad.rows() != kDof)
    throw std::invalid_argument("from_kdl: expected 6 joints, got " + std::to_string(q_rad.rows()));
  return q_rad.data;
}

Pose from_kdl(const KDL::Frame& X) {
  Pose out = Pose::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) out.matrix()(r, c) = X.M(r, c);
    out.matrix()(r, 3) = X.p(r);
  }
  return out;
}

Matrix6 from_kdl(const KDL::Jacobian& J) {
  if (J.columns() != kDof)
    throw std::invalid_argument("from_kdl: expected a 6-column Jacobian, got " +
                                std::to_string(J.columns()));
  return J.data;
}

}  // namespace puma::testing

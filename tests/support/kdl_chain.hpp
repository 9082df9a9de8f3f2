// The PUMA 560 as Orocos KDL chains, built from the model data alone (never from our own
// kinematics code), for the oracle tests (tests/golden) and the benchmark peer (tools/bench);
// and the conversions between KDL and our types.
//
// KDL conventions these helpers rely on (checked against the KDL 1.5 sources, and pinned by
// tests/golden/test_kdl_conventions.cpp):
//  - A Segment's pose is joint.pose(q) * f_tip; its inertia is expressed in its tip frame
//    (reference point the tip origin, tip axes), which is where ChainIdSolver_RNE and
//    ChainDynParam use it.
//  - RigidBodyInertia(m, c, I_c) takes the rotational inertia I_c about the COM (c is the
//    vector from the reference point to the COM); the constructor itself moves it to the
//    reference point: I_o = I_c + m (|c|^2 1 - c c^T). So no manual shift is done here.
//  - operator*(Frame X_ab, RigidBodyInertia I_b) gives the same body's inertia in frame a.
//  - ChainIdSolver_RNE (and ChainFdSolver_RNE) take f_ext[i] as the wrench the environment
//    applies ON segment i, (force, moment) expressed in segment i's tip frame, moment about
//    the tip origin: the recursion uses f_i = I a + v x (I v) - f_ext[i]. Our F_e is the
//    opposite wrench (the tool ON the environment) in frame 0, so the tool segment gets
//    f_ext = -(R_E0 f, R_E0 m). Pinned in tests/golden/test_kdl_dynamics.cpp.
//  - ChainDynParam, ChainIdSolver_RNE and ChainFdSolver_RNE keep a reference to the chain
//    (not the copy their documentation promises): the chain must outlive the solver.
//  - ChainJntToJacSolver's Jacobian has rows (vx vy vz wx wy wz), reference point the chain
//    tip, expressed in the chain's base frame: the same layout as our geometric Jacobian.
#pragma once

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>

#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/kinematics/jacobian.hpp"
#include "puma560/model/model.hpp"

namespace puma::testing {

// Whether the chains' joints carry the reflected rotor inertia Jm G^2 of the model data as
// KDL's 1-D joint inertia (Joint(..., inertia)), which KDL 1.5 adds to the diagonal of
// ChainDynParam::JntToMass and as inertia * qdd to ChainIdSolver_RNE (hence also to
// ChainFdSolver_RNE). Off by default: the oracle tests add Jm G^2 to KDL's outputs by hand
// and check that KDL's joint inertia gives the same.
enum class RotorInertia { none, in_joints };

// The literal SPEC chain, 13 segments: for each joint i, a fixed segment with tip
// RotX(alpha_{i-1}) TransX(a_{i-1}) TransZ(d_i), then a RotZ joint segment with identity tip
// carrying link i's inertia (its tip frame is modified-DH frame i: RotZ(theta_i) and
// TransZ(d_i) commute); then a fixed segment TransZ(l6) for the tool frame E.
// Segment 2i+1 (0-based) ends at frame i+1; the last segment ends at frame E.
// Throws std::invalid_argument when tool_length_m is not finite.
KDL::Chain make_oracle_chain(const Model& model, double tool_length_m,
                             RotorInertia rotor = RotorInertia::none);

// The fewest segments that give the same kinematics and dynamics, 6 segments: segment i is
// a RotZ joint whose tip is TransZ(d_i) RotX(alpha_i) TransX(a_i) (the next row's fixed
// part), the last one's tip TransZ(d_6 + l6), i.e. frame E. Link i's inertia is moved into
// the segment's tip frame. The chain base is frame 0, which needs alpha_0 = a_0 = 0.
// Throws std::invalid_argument when alpha_0 or a_0 is not zero, or tool_length_m is not
// finite.
KDL::Chain make_fast_chain(const Model& model, double tool_length_m,
                           RotorInertia rotor = RotorInertia::none);

// Jm G^2 per joint [kg m^2], link side, straight from the model data's motor entries.
JointVector reflected_rotor_inertia(const Model& model);

KDL::JntArray to_kdl(const JointVector& q_rad);
KDL::Frame to_kdl(const Pose& X);
JointVector from_kdl(const KDL::JntArray& q_rad);  // throws std::invalid_argument unless 6 rows
Pose from_kdl(const KDL::Frame& X);
// Rows (vx vy vz wx wy wz) as KDL stores them. Throws std::invalid_argument unless 6 columns.
Matrix6 from_kdl(const KDL::Jacobian& J);

}  // namespace puma::testing

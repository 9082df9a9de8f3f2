#include "puma560/control/task_reference.hpp"

#include <algorithm>
#include <initializer_list>
#include <stdexcept>

namespace puma {

namespace {

// [w]x, so that d/dt R_0E = [w]x R_0E for w in frame 0.
Eigen::Matrix3d skew(const Eigen::Vector3d& w) noexcept {
  Eigen::Matrix3d S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

// The corners of each bang-bang profile (start, end of acceleration, start of deceleration,
// end) and the contact time, sorted, each once.
std::vector<double> switching_times_of(std::initializer_list<const BangBangProfile*> profiles,
                                       double contact_time_s) {
  std::vector<double> v;
  for (const BangBangProfile* p : profiles) {
    const double t0 = p->start_time_s, t1 = p->acceleration_time_s, T = p->duration_s;
    for (double t : {t0, t0 + t1, t0 + T - t1, t0 + T}) v.push_back(t);
  }
  v.push_back(contact_time_s);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

Eigen::Matrix3d planar_compliance_rotation(const ContactPlane& plane) noexcept {
  Eigen::Matrix3d R;
  R.row(0) = plane.tangent_0.transpose();
  R.row(1) = -Eigen::Vector3d::UnitY().transpose();
  R.row(2) = -plane.normal_0.transpose();
  return R;
}

PlanarTaskReference::PlanarTaskReference(PlanarTrajectory trajectory)
    : TrajectoryTaskReference(std::move(trajectory)),
      R_c0_(planar_compliance_rotation(planar_contact_plane(traj_))) {}

ReferenceSample PlanarTaskReference::sample(double t_s) const {
  ReferenceSample s;
  s.desired = planar_task_sample(traj_, t_s).cartesian;
  s.mode = mode_at(t_s);
  s.R_c0 = R_c0_;
  s.R_c0_dot.setZero();
  return s;
}

std::vector<double> task_switching_times(const PlanarTrajectory& t) {
  return switching_times_of({&t.alpha, &t.r}, t.contact_time_s);
}

std::vector<double> task_switching_times(const SphereTrajectory& t) {
  return switching_times_of({&t.approach, &t.u, &t.v}, t.contact_time_s);
}

SphereTaskReference::SphereTaskReference(SphereTrajectory trajectory)
    : TrajectoryTaskReference(std::move(trajectory)) {}

ReferenceSample SphereTaskReference::sample(double t_s) const {
  ReferenceSample s;
  s.desired = sphere_task_sample(traj_, t_s);
  s.mode = mode_at(t_s);
  // c = E^d: R_c0 = R_0E^d^T, d/dt R_0E^d^T = ([w]x R_0E^d)^T = -R_c0 [w]x.
  s.R_c0 = s.desired.R_0E.transpose();
  s.R_c0_dot = -s.R_c0 * skew(s.desired.w_0E_rad_s);
  return s;
}

ConstantPoseReference::ConstantPoseReference(ControlSpace space, const Pose& X_0E) : space_(space) {
  sample_.phase = TaskPhase::free_motion;
  sample_.p_0E_m = X_0E.translation();
  sample_.R_0E = X_0E.linear();
  fill_euler_zyz(sample_);
  if (space == ControlSpace::planar) {
    const Eigen::Matrix3d& R = sample_.R_0E;
    if (std::abs(R(1, 1) - 1.0) > 1e-9) {
      throw std::invalid_argument(
          "ConstantPoseReference: a planar pose must be a rotation about y0");
    }
  } else if (!sample_.euler_defined) {
    throw std::invalid_argument(
        "ConstantPoseReference: the pose is at the Z-Y-Z Euler singularity (sin beta = 0)");
  }
}

ReferenceSample ConstantPoseReference::sample(double t_s) const {
  ReferenceSample s;
  s.desired = sample_;
  s.desired.t_s = t_s;
  return s;
}

}  // namespace puma

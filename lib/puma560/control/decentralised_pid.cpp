#include "puma560/control/decentralised_pid.hpp"

#include <cmath>
#include <random>
#include <stdexcept>
#include <string>

#include "puma560/dynamics/joint_space_inertia.hpp"

namespace puma {

InertiaDiagonalMaximum max_inertia_diagonal(const DynamicModel& dm, const JointVector& lower_rad,
                                            const JointVector& upper_rad, int samples,
                                            std::uint64_t seed) {
  for (int j = 0; j < kDof; ++j) {
    if (!std::isfinite(lower_rad[j]) || !std::isfinite(upper_rad[j]) ||
        lower_rad[j] > upper_rad[j]) {
      throw std::invalid_argument("max_inertia_diagonal: bad joint box at joint " +
                                  std::to_string(j + 1));
    }
  }
  InertiaDiagonalMaximum out;
  out.a_kg_m2.setConstant(-1);
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> U(0.0, 1.0);
  auto consider = [&](const JointVector& q) {
    const JointVector d = joint_space_inertia(dm, q).diagonal();
    for (int j = 0; j < kDof; ++j) {
      if (d[j] > out.a_kg_m2[j]) {
        out.a_kg_m2[j] = d[j];
        out.argmax_rad[static_cast<std::size_t>(j)] = q;
      }
    }
  };
  for (int s = 0; s < samples; ++s) {
    JointVector q;
    for (int j = 0; j < kDof; ++j) q[j] = lower_rad[j] + (upper_rad[j] - lower_rad[j]) * U(rng);
    consider(q);
  }
  // Coordinate search per diagonal entry: a 1-D grid on each coordinate (bounds included),
  // shrinking around the best point.
  for (int j = 0; j < kDof; ++j) {
    JointVector q = out.argmax_rad[static_cast<std::size_t>(j)];
    double best = out.a_kg_m2[j];
    JointVector width = upper_rad - lower_rad;
    for (int round = 0; round < 30; ++round) {
      for (int k = 0; k < kDof; ++k) {
        const double a = std::max(lower_rad[k], q[k] - width[k] / 2),
                     b = std::min(upper_rad[k], q[k] + width[k] / 2);
        for (int g = 0; g <= 16; ++g) {
          JointVector t = q;
          t[k] = a + (b - a) * g / 16.0;
          const double v = joint_space_inertia(dm, t)(j, j);
          if (v > best) {
            best = v;
            q = t;
          }
        }
      }
      width *= 0.5;
    }
    out.a_kg_m2[j] = best;
    out.argmax_rad[static_cast<std::size_t>(j)] = q;
  }
  return out;
}

JointPidGains decentralised_pid_gains(const DynamicModel& dm, const JointVector& a,
                                      const std::vector<int>& free_joints,
                                      const Eigen::VectorXd& omega) {
  const auto n = static_cast<Eigen::Index>(free_joints.size());
  if (omega.size() != n)
    throw std::invalid_argument("decentralised_pid_gains: omega needs one entry per free joint");
  JointPidGains g{Eigen::VectorXd(n), Eigen::VectorXd(n), Eigen::VectorXd(n)};
  for (Eigen::Index k = 0; k < n; ++k) {
    const int j = free_joints[static_cast<std::size_t>(k)];
    const double w = omega[k], aj = a[j];
    const double Fv = dm.options.include_friction
                          ? dm.friction[static_cast<std::size_t>(j)].viscous_N_m_s_rad
                          : 0.0;
    if (!(w > 0) || !(aj > 0) || !(3 * aj * w > Fv)) {
      throw std::invalid_argument("decentralised_pid_gains: joint " + std::to_string(j + 1) +
                                  " needs omega > 0, a_j > 0 and 3 a_j omega > F_vj");
    }
    // a_j (s + w)^3 = a_j s^3 + 3 a_j w s^2 + 3 a_j w^2 s + a_j w^3, matched to (2.26) closed by
    // (2.25).
    g.Kp[k] = 3 * aj * w * w;
    g.Kv[k] = 3 * aj * w - Fv;
    g.Ki[k] = aj * w * w * w;
  }
  return g;
}

DecentralisedPidController::DecentralisedPidController(
    std::vector<int> free_joints, std::shared_ptr<const JointReference> reference,
    JointPidGains gains)
    : free_joints_(std::move(free_joints)),
      reference_(std::move(reference)),
      gains_(std::move(gains)) {
  if (!reference_) throw std::invalid_argument("decentralised PID: no joint reference");
  validate_joint_pid_gains(gains_, static_cast<Eigen::Index>(free_joints_.size()),
                           "decentralised PID");
}

JointVector DecentralisedPidController::torque(const ControllerInput& in) const {
  const JointReferenceSample d = reference_->sample(in.t_s);
  JointVector out = JointVector::Zero();
  for (std::size_t k = 0; k < free_joints_.size(); ++k) {
    const int j = free_joints_[k];
    const auto i = static_cast<Eigen::Index>(k);
    const double z = k < in.state.size() ? in.state[k] : 0.0;
    // Thesis (2.25), joint by joint.
    out[j] = gains_.Kp[i] * (d.q_rad[j] - in.q_rad[j]) +
             gains_.Kv[i] * (d.qd_rad_s[j] - in.qd_rad_s[j]) + gains_.Ki[i] * z;
  }
  return out;
}

void DecentralisedPidController::state_rate(const ControllerInput& in,
                                            std::span<double> rate) const {
  const JointReferenceSample d = reference_->sample(in.t_s);
  for (std::size_t k = 0; k < free_joints_.size(); ++k)
    rate[k] = d.q_rad[free_joints_[k]] - in.q_rad[free_joints_[k]];
}

}  // namespace puma

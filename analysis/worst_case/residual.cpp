// The model-error residuals of the DNL and passive laws at one state (residual.hpp).
#include "residual.hpp"

#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"

namespace puma::worst_case {

const char* to_string(PositionLaw law) noexcept {
  return law == PositionLaw::dnl ? "dnl" : "passive";
}

std::vector<int> nonzero_parameters(const DynamicModel& truth) {
  const ParameterVector chi = parameter_vector(truth);
  std::vector<int> k;
  for (int i = 0; i < kParameterCount; ++i)
    if (chi(i) != 0.0) k.push_back(i);
  return k;
}

ParameterVector full_delta(const ResidualSetup& s, const Eigen::VectorXd& delta_active) {
  if (delta_active.size() != static_cast<Eigen::Index>(s.active.size()))
    throw std::invalid_argument("worst_case: delta has the wrong size");
  ParameterVector d = ParameterVector::Zero();
  for (std::size_t j = 0; j < s.active.size(); ++j)
    d(s.active[j]) = delta_active(static_cast<Eigen::Index>(j));
  return d;
}

DynamicModel estimate_for(const ResidualSetup& s, const Eigen::VectorXd& delta_active) {
  const ParameterVector chi = parameter_vector(s.truth);
  return with_parameters(s.truth,
                         chi.cwiseProduct(ParameterVector::Ones() + full_delta(s, delta_active)));
}

ResidualAtState::ResidualAtState(const ResidualSetup& setup, const ArmState& state)
    : setup_(&setup), state_(state), chi_(parameter_vector(setup.truth)) {
  if (!setup.truth.options.include_rotor_inertia)
    throw std::invalid_argument(
        "worst_case: the regressor includes the rotor inertia; the model must too");
  const auto n = static_cast<Eigen::Index>(setup.free_joints.size());
  if (state.PJ.cols() != n)
    throw std::invalid_argument("worst_case: P J does not match the free joints");
  if (setup.law == PositionLaw::passive && setup.K_D.size() != n)
    throw std::invalid_argument("worst_case: K_D does not match the free joints");
  const Regressor Y = regressor(setup.truth, state.q_rad, state.qd_rad_s, state.qdd_rad_s2);
  W_.resize(n, dimension());
  for (int j = 0; j < dimension(); ++j) {
    const int k = setup.active[static_cast<std::size_t>(j)];
    for (Eigen::Index r = 0; r < n; ++r)
      W_(r, j) = -chi_(k) * Y(setup.free_joints[static_cast<std::size_t>(r)], k);
  }
  Y_gravity_ = regressor(setup.truth, state.q_rad, JointVector::Zero(), JointVector::Zero());
  const Eigen::MatrixXd A =
      joint_space_inertia(setup.truth, state.q_rad)(setup.free_joints, setup.free_joints);
  L_ = A.llt().matrixL();
}

JointVector ResidualAtState::pad(const Eigen::VectorXd& v_free) const {
  JointVector v = JointVector::Zero();
  for (std::size_t r = 0; r < setup_->free_joints.size(); ++r)
    v(setup_->free_joints[r]) = v_free(static_cast<Eigen::Index>(r));
  return v;
}

Eigen::MatrixXd ResidualAtState::matrix(const Eigen::VectorXd& delta) const {
  const DynamicModel est = estimate_for(*setup_, delta);
  const std::vector<int>& fj = setup_->free_joints;
  if (setup_->law == PositionLaw::dnl) return joint_space_inertia(est, state_.q_rad)(fj, fj);
  Eigen::MatrixXd M = coriolis_matrix(est, state_.q_rad, state_.qd_rad_s)(fj, fj);
  M.diagonal() += setup_->K_D;
  return M;
}

Eigen::VectorXd ResidualAtState::residual(const Eigen::VectorXd& delta) const {
  return state_.PJ * matrix(delta).partialPivLu().solve(W_ * delta);
}

Eigen::MatrixXd ResidualAtState::frozen_gain(const Eigen::VectorXd& delta_for_matrix) const {
  return state_.PJ * matrix(delta_for_matrix).partialPivLu().solve(W_);
}

double ResidualAtState::component(int i, const Eigen::VectorXd& delta,
                                  Eigen::VectorXd* grad) const {
  const Eigen::MatrixXd M = matrix(delta);
  const Eigen::PartialPivLU<Eigen::MatrixXd> lu(M);
  const Eigen::VectorXd v = lu.solve(W_ * delta);
  const double f = state_.PJ.row(i).dot(v);
  if (grad == nullptr) return f;
  // u = M^-T (PJ)_i^T
  const Eigen::VectorXd u = M.transpose().partialPivLu().solve(state_.PJ.row(i).transpose());
  const JointVector ub = pad(u), vb = pad(v);
  Eigen::Matrix<double, 1, kParameterCount> uMk;  // u^T M_k v for every parameter k
  if (setup_->law == PositionLaw::dnl) {
    uMk = ub.transpose() *
          (regressor(setup_->truth, state_.q_rad, JointVector::Zero(), vb) - Y_gravity_);
  } else {
    const Regressor Yp =
        regressor(setup_->truth, state_.q_rad, state_.qd_rad_s + vb, JointVector::Zero());
    const Regressor Ym =
        regressor(setup_->truth, state_.q_rad, state_.qd_rad_s - vb, JointVector::Zero());
    uMk = 0.25 * ub.transpose() * (Yp - Ym);
  }
  grad->resize(dimension());
  const Eigen::VectorXd uW = W_.transpose() * u;  // u^T W_k = -chi_k u^T Y_k
  for (int j = 0; j < dimension(); ++j) {
    const int k = setup_->active[static_cast<std::size_t>(j)];
    (*grad)(j) = uW(j) - chi_(k) * uMk(k);
  }
  return f;
}

Eigen::MatrixXd AffineMatrixFamily::at(const Eigen::VectorXd& delta) const {
  Eigen::MatrixXd M = base;
  for (std::size_t j = 0; j < slopes.size(); ++j)
    M += delta(static_cast<Eigen::Index>(j)) * slopes[j];
  return M;
}

AffineMatrixFamily ResidualAtState::inertia_family() const {
  const std::vector<int>& fj = setup_->free_joints;
  const auto n = static_cast<Eigen::Index>(fj.size());
  AffineMatrixFamily F;
  F.base = true_inertia();
  F.slopes.assign(static_cast<std::size_t>(dimension()), Eigen::MatrixXd::Zero(n, n));
  for (Eigen::Index c = 0; c < n; ++c) {
    JointVector e = JointVector::Zero();
    e(fj[static_cast<std::size_t>(c)]) = 1;
    const Regressor Ya =
        regressor(setup_->truth, state_.q_rad, JointVector::Zero(), e) - Y_gravity_;
    for (int j = 0; j < dimension(); ++j) {
      const int k = setup_->active[static_cast<std::size_t>(j)];
      for (Eigen::Index r = 0; r < n; ++r)
        F.slopes[static_cast<std::size_t>(j)](r, c) =
            chi_(k) * Ya(fj[static_cast<std::size_t>(r)], k);
    }
  }
  return F;
}

AffineMatrixFamily ResidualAtState::matrix_family() const {
  if (setup_->law == PositionLaw::dnl) return inertia_family();
  const std::vector<int>& fj = setup_->free_joints;
  const auto n = static_cast<Eigen::Index>(fj.size());
  AffineMatrixFamily F;
  F.base = matrix(Eigen::VectorXd::Zero(dimension()));
  F.slopes.assign(static_cast<std::size_t>(dimension()), Eigen::MatrixXd::Zero(n, n));
  for (Eigen::Index c = 0; c < n; ++c) {
    JointVector e = JointVector::Zero();
    e(fj[static_cast<std::size_t>(c)]) = 1;
    const Regressor Yp =
        regressor(setup_->truth, state_.q_rad, state_.qd_rad_s + e, JointVector::Zero());
    const Regressor Ym =
        regressor(setup_->truth, state_.q_rad, state_.qd_rad_s - e, JointVector::Zero());
    for (int j = 0; j < dimension(); ++j) {
      const int k = setup_->active[static_cast<std::size_t>(j)];
      for (Eigen::Index r = 0; r < n; ++r)
        F.slopes[static_cast<std::size_t>(j)](r, c) =
            0.25 * chi_(k) *
            (Yp(fj[static_cast<std::size_t>(r)], k) - Ym(fj[static_cast<std::size_t>(r)], k));
    }
  }
  return F;
}

double ResidualAtState::inertia_ratio(const Eigen::VectorXd& delta, Eigen::VectorXd* grad) const {
  const DynamicModel est = estimate_for(*setup_, delta);
  const std::vector<int>& fj = setup_->free_joints;
  const Eigen::MatrixXd A_hat = joint_space_inertia(est, state_.q_rad)(fj, fj);
  const Eigen::MatrixXd Li =
      L_.triangularView<Eigen::Lower>().solve(Eigen::MatrixXd::Identity(L_.rows(), L_.cols()));
  const Eigen::MatrixXd S = Li * A_hat * Li.transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (S + S.transpose()));
  const double lambda = es.eigenvalues()(0);
  if (grad != nullptr) {
    const Eigen::VectorXd z = Li.transpose() * es.eigenvectors().col(0);
    const JointVector zb = pad(z);
    const Eigen::Matrix<double, 1, kParameterCount> zAk =
        zb.transpose() *
        (regressor(setup_->truth, state_.q_rad, JointVector::Zero(), zb) - Y_gravity_);
    grad->resize(dimension());
    for (int j = 0; j < dimension(); ++j) {
      const int k = setup_->active[static_cast<std::size_t>(j)];
      (*grad)(j) = chi_(k) * zAk(k);
    }
  }
  return lambda;
}

}  // namespace puma::worst_case

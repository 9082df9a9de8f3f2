// The linearised force loop for other force gains without linearising again: the bracket (3.28)
// depends on the state only through the reading F, x_n' = J_n q' and z, so its linear part is
//   C_u = K_f C_z - K_fv [0, J_n],   d_u = K_f d_z,   k_z = K_fi
// (C_z = -dF/dx, d_z = -dF/du: the reading solved with the compensation, which does not involve
// the force gains), and the position part of the controller does not involve them either. The
// equilibrium q does not depend on them (only z_eq = -F^d / K_fi does, with an exact model).
#pragma once

#include "linear_loop.hpp"
#include "puma560/control/hybrid_controller.hpp"

namespace puma::gain_margins {

// The model with (K_f, K_fv, K_fi) replaced; J_n is the z_c row of J_c at the equilibrium, and
// the plant state is (q, q_dot) of J_n.size() joints each.
ForceLoopModel with_force_gains(const ForceLoopModel& m, const Eigen::RowVectorXd& J_n,
                                const ForceLoopGains& g);

}  // namespace puma::gain_margins

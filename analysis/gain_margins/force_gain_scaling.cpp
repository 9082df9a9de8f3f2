#include "force_gain_scaling.hpp"

namespace puma::gain_margins {

ForceLoopModel with_force_gains(const ForceLoopModel& m, const Eigen::RowVectorXd& J_n,
                                const ForceLoopGains& g) {
  ForceLoopModel out = m;
  const Eigen::Index n = J_n.size();
  Eigen::RowVectorXd velocity_row = Eigen::RowVectorXd::Zero(2 * n);
  velocity_row.tail(n) = J_n;
  out.C_u = g.K_f * m.C_z - g.K_fv * velocity_row;
  out.d_u = g.K_f * m.d_z;  // -K_f times the reading's feedthrough from u
  out.k_z = g.K_fi;
  return out;
}

}  // namespace puma::gain_margins

#include "slotine_li.hpp"

namespace puma::lyapunov {

Regressor slotine_li_regressor(const DynamicModel& dm, const JointVector& q, const JointVector& qd,
                               const JointVector& v, const JointVector& a) {
  const JointVector zero = JointVector::Zero();
  return 0.25 * (regressor(dm, q, qd + v, zero) - regressor(dm, q, qd - v, zero)) +
         regressor(dm, q, zero, a);
}

}  // namespace puma::lyapunov

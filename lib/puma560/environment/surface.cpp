#include "puma560/environment/surface.hpp"

#include <cmath>
#include <stdexcept>

#include "puma560/internal/require.hpp"

namespace puma {

void validate(const Surface& surface) {
  if (const auto* p = std::get_if<PlaneSurface>(&surface)) {
    require(p->point_0_m.allFinite() && p->outward_normal_0.allFinite(),
            "plane surface: non-finite point or normal");
    require(std::abs(p->outward_normal_0.norm() - 1) <= 1e-9,
            "plane surface: the normal must have unit length");
  } else {
    const auto& s = std::get<SphereSurface>(surface);
    require(s.centre_0_m.allFinite() && std::isfinite(s.radius_m),
            "sphere surface: non-finite centre or radius");
    require(s.radius_m > 0, "sphere surface: the radius must be > 0");
  }
}

Penetration penetration(const Surface& surface, const Eigen::Vector3d& p, const Eigen::Vector3d& v,
                        const Eigen::Vector3d& a) {
  Penetration out;
  if (const auto* plane = std::get_if<PlaneSurface>(&surface)) {
    const Eigen::Vector3d& n = plane->outward_normal_0;
    out.outward_normal_0 = n;
    out.delta_m = -n.dot(p - plane->point_0_m);
    out.delta_dot_m_s = -n.dot(v);
    out.curvature_term_m_s2 = 0;
  } else {
    const auto& s = std::get<SphereSurface>(surface);
    const Eigen::Vector3d r = p - s.centre_0_m;
    const double dist = r.norm();
    if (!(dist > 0)) throw std::invalid_argument("sphere surface: the tool point is at the centre");
    const Eigen::Vector3d n = r / dist;
    out.outward_normal_0 = n;
    out.delta_m = s.radius_m - dist;
    out.delta_dot_m_s = -n.dot(v);
    // d/dt (n . v) = n . a + n_dot . v, n_dot = (v - n (n . v)) / dist.
    const Eigen::Vector3d v_t = v - n * n.dot(v);
    out.curvature_term_m_s2 = -v_t.squaredNorm() / dist;
  }
  out.delta_ddot_m_s2 = -out.outward_normal_0.dot(a) + out.curvature_term_m_s2;
  return out;
}

}  // namespace puma

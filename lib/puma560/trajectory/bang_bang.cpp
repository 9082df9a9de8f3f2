#include "puma560/trajectory/bang_bang.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace puma {

namespace {

void require(bool ok, const std::string& what, double value) {
  if (!ok)
    throw std::invalid_argument("bang-bang profile: " + what + " (got " + std::to_string(value) +
                                ")");
}

}  // namespace

BangBangProfile bang_bang_profile(double start, double end, double duration_s,
                                  double acceleration_time_s, double start_time_s) {
  require(std::isfinite(start), "start must be finite", start);
  require(std::isfinite(end), "end must be finite", end);
  require(std::isfinite(start_time_s), "start_time_s must be finite", start_time_s);
  require(std::isfinite(duration_s) && duration_s > 0, "duration_s must be finite and > 0",
          duration_s);
  require(std::isfinite(acceleration_time_s) && acceleration_time_s > 0,
          "acceleration_time_s must be finite and > 0", acceleration_time_s);
  require(acceleration_time_s <= 0.5 * duration_s * (1 + 1e-12),
          "acceleration_time_s must be at most half of duration_s = " + std::to_string(duration_s) +
              " (acceleration and deceleration cannot overlap)",
          acceleration_time_s);
  BangBangProfile p;
  p.start_time_s = start_time_s;
  p.start = start;
  p.end = end;
  p.duration_s = duration_s;
  p.acceleration_time_s = std::min(acceleration_time_s, 0.5 * duration_s);
  // (3.6)/(3.13), signed: v = (s_f - s_0) / (T - t1), a = v / t1.
  p.cruise_rate = (end - start) / (duration_s - p.acceleration_time_s);
  p.acceleration = p.cruise_rate / p.acceleration_time_s;
  return p;
}

BangBangProfile bang_bang_time_optimal(double start, double end, double max_rate,
                                       double max_acceleration, double start_time_s) {
  require(std::isfinite(start), "start must be finite", start);
  require(std::isfinite(end), "end must be finite", end);
  require(std::isfinite(start_time_s), "start_time_s must be finite", start_time_s);
  require(std::isfinite(max_rate) && max_rate > 0, "max_rate must be finite and > 0", max_rate);
  require(std::isfinite(max_acceleration) && max_acceleration > 0,
          "max_acceleration must be finite and > 0", max_acceleration);
  const double distance = std::abs(end - start);
  if (distance == 0) {
    BangBangProfile p;
    p.start_time_s = start_time_s;
    p.start = p.end = start;
    return p;
  }
  // Trapezoidal if the rate limit is reached: distance >= v^2 / a.
  const double t1 = distance >= max_rate * max_rate / max_acceleration
                        ? max_rate / max_acceleration
                        : std::sqrt(distance / max_acceleration);
  const double duration =
      distance >= max_rate * max_rate / max_acceleration ? distance / max_rate + t1 : 2 * t1;
  return bang_bang_profile(start, end, duration, t1, start_time_s);
}

ProfileSample evaluate(const BangBangProfile& p, double t_s) noexcept {
  const double tau = t_s - p.start_time_s, T = p.duration_s, t1 = p.acceleration_time_s;
  const double a = p.acceleration, v = p.cruise_rate;
  if (tau < 0 || T <= 0) return {T <= 0 && tau >= 0 ? p.end : p.start, 0, 0};
  if (tau >= T) return {p.end, 0, 0};
  if (tau < t1) return {p.start + 0.5 * a * tau * tau, a * tau, a};  // (3.3)/(3.10)
  if (tau < T - t1) return {p.start + v * (tau - 0.5 * t1), v, 0};   // (3.4)/(3.11)
  const double r = T - tau;
  return {p.end - 0.5 * a * r * r, a * r, -a};  // (3.5)/(3.12)
}

}  // namespace puma

// The rest-to-rest "bang-bang" (trapezoidal velocity) profile of the thesis, (3.3)-(3.6)
// for alpha(t) and (3.10)-(3.13) for r(t), written once for any scalar s (m or rad):
// constant acceleration a for t1, constant rate v, constant deceleration -a for t1.
// The thesis parameterises it by the duration T and the acceleration time t1
// (v = (s_end - s_start) / (T - t1), a = v / t1); bang_bang_time_optimal builds the other
// usual form, the shortest profile under rate and acceleration limits.
// Sign conventions here are signed (v and a carry the direction of motion); the thesis
// writes magnitudes with explicit minus signs, see proofs/trajectories.md.
#pragma once

namespace puma {

// Build with bang_bang_profile or bang_bang_time_optimal (they validate and derive the
// last two fields).
struct BangBangProfile {
  double start_time_s = 0;
  double start = 0;                // s(t <= t0)
  double end = 0;                  // s(t >= t0 + T)
  double duration_s = 0;           // T
  double acceleration_time_s = 0;  // t1, 0 < t1 <= T/2 (T/2: triangular rate profile)
  double cruise_rate = 0;          // v = (end - start) / (T - t1), the peak rate (signed)
  double acceleration = 0;         // a = v / t1 (signed)
  double end_time_s() const noexcept { return start_time_s + duration_s; }
};

struct ProfileSample {
  double s = 0;       // value
  double s_dot = 0;   // rate
  double s_ddot = 0;  // acceleration; right-continuous at the switching instants
};

// (3.3)-(3.6) / (3.10)-(3.13) from the duration and the acceleration time.
// Throws std::invalid_argument when a value is not finite, duration_s <= 0, or
// acceleration_time_s is not in (0, duration_s / 2]; the message names the value.
BangBangProfile bang_bang_profile(double start, double end, double duration_s,
                                  double acceleration_time_s, double start_time_s = 0);

// The shortest rest-to-rest profile with |s_dot| <= max_rate and |s_ddot| <= max_acceleration:
// trapezoidal with t1 = max_rate / max_acceleration when the distance allows it, otherwise
// triangular with t1 = sqrt(|end - start| / max_acceleration). A zero distance gives a
// zero-duration profile (constant s).
// Throws std::invalid_argument when a value is not finite or a limit is not positive.
BangBangProfile bang_bang_time_optimal(double start, double end, double max_rate,
                                       double max_acceleration, double start_time_s = 0);

// s(t), s_dot(t), s_ddot(t); at rest at `start` before t0 and at `end` after t0 + T.
ProfileSample evaluate(const BangBangProfile& profile, double t_s) noexcept;

}  // namespace puma

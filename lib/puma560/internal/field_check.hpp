// The checks of a parameter struct's fields, each refusal naming the struct, the field, what
// it must be and the value it got (std::invalid_argument):
//   "planar task parameters: radius_m must be finite and > 0 (got -0.100000)".
// Internal (not installed): shared by the validate() functions of the task parameters.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace puma {

class FieldCheck {
 public:
  explicit FieldCheck(std::string_view owner) : owner_(owner) {}

  void that(bool ok, std::string_view field, std::string_view expected, double value) const {
    if (!ok) [[unlikely]]
      throw std::invalid_argument(owner_ + ": " + std::string(field) + " must be " +
                                  std::string(expected) + " (got " + std::to_string(value) + ")");
  }
  void finite(std::string_view field, double value) const {
    that(std::isfinite(value), field, "finite", value);
  }
  void positive(std::string_view field, double value) const {
    that(std::isfinite(value) && value > 0, field, "finite and > 0", value);
  }
  void non_negative(std::string_view field, double value) const {
    that(std::isfinite(value) && value >= 0, field, "finite and >= 0", value);
  }
  // The acceleration time t1 of a bang-bang profile of duration T: in (0, T / 2].
  void acceleration_time(std::string_view field, double t1, std::string_view duration_field,
                         double T) const {
    that(std::isfinite(t1) && t1 > 0 && t1 <= 0.5 * T, field,
         "in (0, " + std::string(duration_field) + " / 2] = (0, " + std::to_string(0.5 * T) + "]",
         t1);
  }
  // A bang-bang phase (lib/puma560/trajectory/bang_bang.hpp): its duration T finite and > 0,
  // then its acceleration time t1 in (0, T / 2].
  void bang_bang_phase(std::string_view duration_field, double T,
                       std::string_view acceleration_field, double t1) const {
    positive(duration_field, T);
    acceleration_time(acceleration_field, t1, duration_field, T);
  }

 private:
  std::string owner_;
};

}  // namespace puma

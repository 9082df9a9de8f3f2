// Preconditions that throw, in the spirit of Drake's DRAKE_THROW_UNLESS: one line a check,
// with the message the caller documents. Internal (not installed): the library's .cpp files,
// the programs and the tests share it.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <string_view>

namespace puma {

// Throws E (std::invalid_argument unless told otherwise) with `message` unless `condition`.
// The message is built before the test: on a hot path pass a literal (no allocation).
template <class E = std::invalid_argument>
void require(bool condition, const char* message) {
  if (!condition) [[unlikely]]
    throw E(message);
}
template <class E = std::invalid_argument>
void require(bool condition, const std::string& message) {
  if (!condition) [[unlikely]]
    throw E(message);
}

// std::invalid_argument "<what> must be finite and > 0" unless x is (the message is built
// only when it throws).
inline void require_finite_positive(double x, std::string_view what) {
  if (!(std::isfinite(x) && x > 0)) [[unlikely]]
    throw std::invalid_argument(std::string(what) + " must be finite and > 0");
}

// std::invalid_argument "<what> must be finite and >= 0" unless x is.
inline void require_finite_non_negative(double x, std::string_view what) {
  if (!(std::isfinite(x) && x >= 0)) [[unlikely]]
    throw std::invalid_argument(std::string(what) + " must be finite and >= 0");
}

}  // namespace puma

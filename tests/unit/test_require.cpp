// The precondition helpers of lib/puma560/internal/require.hpp: the exception type and the
// message of each, and no exception when the condition holds.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "puma560/internal/require.hpp"

namespace puma {
namespace {

template <class E, class F>
std::string message_of(F f) {
  try {
    f();
  } catch (const E& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(Require, ThrowsInvalidArgumentWithTheMessageUnlessTheConditionHolds) {
  EXPECT_NO_THROW(require(true, "never"));
  EXPECT_EQ(message_of<std::invalid_argument>([] { require(false, "x must be > 0"); }),
            "x must be > 0");
  const std::string built = "joint " + std::to_string(3) + " is out of range";
  EXPECT_EQ(message_of<std::invalid_argument>([&] { require(false, built); }), built);
}

TEST(Require, ThrowsTheTypeItIsGiven) {
  EXPECT_EQ(message_of<std::domain_error>([] { require<std::domain_error>(false, "domain"); }),
            "domain");
  EXPECT_THROW(require<std::runtime_error>(1 > 2, std::string("runtime")), std::runtime_error);
}

TEST(Require, FinitePositiveRefusesZeroNegativeNaNAndInfinity) {
  EXPECT_NO_THROW(require_finite_positive(1e-300, "step_s"));
  for (double bad : {0.0, -0.0, -1.0, std::nan(""), std::numeric_limits<double>::infinity()})
    EXPECT_EQ(message_of<std::invalid_argument>([&] { require_finite_positive(bad, "step_s"); }),
              "step_s must be finite and > 0")
        << bad;
}

TEST(Require, FiniteNonNegativeAcceptsZeroAndRefusesNegativeNaNAndInfinity) {
  EXPECT_NO_THROW(require_finite_non_negative(0.0, "K_f"));
  EXPECT_NO_THROW(require_finite_non_negative(-0.0, "K_f"));
  for (double bad : {-1e-300, std::nan(""), -std::numeric_limits<double>::infinity()})
    EXPECT_EQ(message_of<std::invalid_argument>([&] { require_finite_non_negative(bad, "K_f"); }),
              "K_f must be finite and >= 0")
        << bad;
}

}  // namespace
}  // namespace puma

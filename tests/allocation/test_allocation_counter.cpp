// The counter itself can fail: it sees the allocations it must see, and none that are not.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "allocation/allocation_counter.hpp"

namespace {

using puma::testing::allocations_during;

// Keeps the compiler from eliding a new/delete pair ([expr.new] allows it).
void* volatile g_sink = nullptr;

TEST(AllocationCounter, CountsEveryFormOfNew) {
  EXPECT_EQ(allocations_during([] {
              auto p = std::make_unique<int>(1);
              g_sink = p.get();
            }),
            1);
  EXPECT_EQ(allocations_during([] {
              std::vector<double> v(7);
              g_sink = v.data();
            }),
            1);
  EXPECT_EQ(allocations_during([] {
              struct alignas(64) Wide {
                double x[8];
              };
              auto p = std::make_unique<Wide>();
              g_sink = p.get();
            }),
            1);
  EXPECT_EQ(allocations_during([] {
              auto* p = new (std::nothrow) int[3];
              g_sink = p;
              delete[] p;
            }),
            1);
}

// Eigen's dynamic matrices allocate with std::malloc (its aligned_malloc), not operator new:
// the malloc level must see them.
TEST(AllocationCounter, CountsEigenAndCAllocations) {
  EXPECT_EQ(allocations_during([] {
              Eigen::VectorXd v = Eigen::VectorXd::Ones(6);
              g_sink = v.data();
            }),
            1);
  EXPECT_EQ(allocations_during([] {
              Eigen::MatrixXd a = Eigen::MatrixXd::Identity(3, 3), b = a * a;
              g_sink = b.data();
            }),
            2);
  EXPECT_EQ(allocations_during([] {
              void* p = std::malloc(16);
              g_sink = p;
              std::free(p);
            }),
            1);
}

TEST(AllocationCounter, FixedSizeWorkAllocatesNothing) {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Identity();
  Eigen::Matrix<double, 6, 1> x = Eigen::Matrix<double, 6, 1>::Ones();
  EXPECT_EQ(allocations_during([&] { x = A * x + x; }), 0);
  EXPECT_DOUBLE_EQ(x(0), 2.0);
  const std::string s = "short";  // within the small-string buffer
  EXPECT_EQ(allocations_during([&] { std::string t = s; }), 0);
}

}  // namespace

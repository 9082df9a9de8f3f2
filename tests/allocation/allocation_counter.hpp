// Counting heap allocations (issue 19): the allocation_tests binary replaces the global
// operator new (every form, counting_new.cpp), so a test can prove that a control step, a
// state rate or a plant evaluation allocates nothing once its objects are constructed:
//   EXPECT_EQ(puma::testing::allocations_during([&] { tau = ctl.torque(in); }), 0);
// Only allocations made by the calling thread are counted. The counter is in this binary
// alone: the library and the other test binaries keep the ordinary operator new.
#pragma once

#include <utility>

namespace puma::testing {

// Heap allocations (calls of any global operator new) made by this thread so far.
long allocation_count() noexcept;

// The number of heap allocations this thread makes while f() runs.
template <class F>
long allocations_during(F&& f) {
  const long before = allocation_count();
  std::forward<F>(f)();
  return allocation_count() - before;
}

}  // namespace puma::testing

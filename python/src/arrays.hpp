// Conversions between numpy arrays and the library's fixed-size Eigen types, with the checks
// every binding shares: shape, dtype (anything numpy converts to float64; complex, strings and
// objects are refused), finiteness. Bad input raises TypeError (cannot be read as numbers) or
// ValueError (wrong shape, NaN or infinite entry), the message naming the argument.
#pragma once

#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "puma560/kinematics/forward_kinematics.hpp"
#include "puma560/model/types.hpp"

namespace puma::python {

namespace py = pybind11;

// A C-ordered float64 array (converted from the caller's object when needed).
using DoubleArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

// obj as a C-ordered float64 array. TypeError naming `what` when numpy cannot convert it to
// real numbers (a string, None, a complex or object array).
DoubleArray as_double_array(const py::handle& obj, const std::string& what);

// A stack of `rows` x `cols` items: either one item (shape (rows, cols), or (cols,) when
// rows == 1) or a batch with one leading axis (shape (N, rows, cols), or (N, cols)).
struct Stack {
  DoubleArray array;
  bool batched = false;
  py::ssize_t count = 1;  // N (1 for a single item)
  const double* item(py::ssize_t i) const { return array.data() + i * item_size; }
  py::ssize_t item_size = 0;
};

// The item shape is (cols,) when rows == 1, else (rows, cols). ValueError naming `what` when the
// shape is neither the item's nor a batch of it, or when an entry is NaN or infinite (with its
// index).
Stack as_stack(const py::handle& obj, const std::string& what, py::ssize_t rows, py::ssize_t cols);

// Stacks of joint vectors (6,) / (N, 6), and of homogeneous transforms (4, 4) / (N, 4, 4).
inline Stack joint_stack(const py::handle& obj, const std::string& what) {
  return as_stack(obj, what, 1, kDof);
}
inline Stack pose_stack(const py::handle& obj, const std::string& what) {
  return as_stack(obj, what, 4, 4);
}

// ValueError unless `b` has the same batch shape as `a` (both single, or both N items), naming
// both arguments.
void require_same_count(const Stack& a, const std::string& what_a, const Stack& b,
                        const std::string& what_b);

// The arguments of one call are each one item or a batch of the same N items (a single item is
// used for every index): the first batched one, or `first` when none is. ValueError naming the
// arguments when two batches differ in N.
const Stack& common_batch(std::initializer_list<std::pair<const Stack*, const char*>> args);

// Item i of a stack (item 0 of a single item, whatever i).
inline JointVector joint_vector_at(const Stack& s, py::ssize_t i) {
  return Eigen::Map<const JointVector>(s.item(s.batched ? i : 0));
}

// The pose of item i: the 4x4 row-major. ValueError naming `what` unless the bottom row is
// exactly (0, 0, 0, 1); the rotation is checked by the inverse kinematics itself.
Pose pose_at(const Stack& s, py::ssize_t i, const std::string& what);

// A new C-ordered float64 array of shape (rows, cols) for one item or (N, rows, cols) for a batch
// (a (cols,) / (N, cols) vector when rows == 1), filled by the caller.
DoubleArray result_like(const Stack& s, py::ssize_t rows, py::ssize_t cols);

// ValueError naming `what` when an entry of the result is NaN or infinite (finite inputs that
// overflow, e.g. q_dot = 1e200): never a silent NaN.
void require_finite_result(const DoubleArray& result, const std::string& what);

// Copies a fixed-size Eigen matrix into item i of a result's buffer (row-major). Takes the raw
// buffer, taken before the GIL is released, so that the loop touches no Python object.
template <typename Matrix>
void store(double* out, py::ssize_t i, const Matrix& M) {
  double* dst = out + i * M.size();
  for (Eigen::Index r = 0; r < M.rows(); ++r)
    for (Eigen::Index c = 0; c < M.cols(); ++c) *dst++ = M(r, c);
}

// f(i) for every item i of `batch` (a fixed-size Eigen matrix of `rows` x `cols`), in C++ with
// the GIL released, into a new array shaped like `batch`'s (see result_like); ValueError naming
// `what` when a result entry is not finite.
template <typename F>
DoubleArray evaluate(const Stack& batch, py::ssize_t rows, py::ssize_t cols,
                     const std::string& what, F&& f) {
  DoubleArray out = result_like(batch, rows, cols);
  double* data = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < batch.count; ++i) store(data, i, f(i));
  }
  require_finite_result(out, what);
  return out;
}

}  // namespace puma::python

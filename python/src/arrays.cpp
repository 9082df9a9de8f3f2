#include "arrays.hpp"

#include <cmath>

namespace puma::python {

namespace {

std::string shape_text(const py::array& a) {
  std::string s = "(";
  for (py::ssize_t d = 0; d < a.ndim(); ++d) s += (d ? ", " : "") + std::to_string(a.shape(d));
  return s + (a.ndim() == 1 ? ",)" : ")");
}

std::string item_shape_text(py::ssize_t rows, py::ssize_t cols) {
  return rows == 1 ? "(" + std::to_string(cols) + ",)"
                   : "(" + std::to_string(rows) + ", " + std::to_string(cols) + ")";
}

std::string index_text(const DoubleArray& a, py::ssize_t flat) {
  std::string s;
  for (py::ssize_t d = a.ndim() - 1; d >= 0; --d) {
    s = std::to_string(flat % a.shape(d)) + (s.empty() ? "" : ", ") + s;
    flat /= a.shape(d);
  }
  return "[" + s + "]";
}

void require_finite(const DoubleArray& a, const std::string& what) {
  const double* p = a.data();
  for (py::ssize_t k = 0; k < a.size(); ++k)
    if (!std::isfinite(p[k]))
      throw py::value_error(what + index_text(a, k) + " is " +
                            py::str(py::float_(p[k])).cast<std::string>() +
                            ": every entry must be a finite number");
}

}  // namespace

DoubleArray as_double_array(const py::handle& obj, const std::string& what) {
  if (py::isinstance<py::str>(obj) || py::isinstance<py::bytes>(obj) || obj.is_none())
    throw py::type_error(what + " must be an array of real numbers, got " +
                         py::str(py::type::handle_of(obj).attr("__name__")).cast<std::string>());
  if (py::isinstance<py::array>(obj)) {
    const char kind = py::reinterpret_borrow<py::array>(obj).dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
      throw py::type_error(
          what + " must be an array of real numbers, got dtype " +
          py::str(py::reinterpret_borrow<py::array>(obj).dtype()).cast<std::string>());
  }
  try {
    // The converting constructor keeps numpy's error (DoubleArray::ensure would clear it).
    return DoubleArray(py::reinterpret_borrow<py::object>(obj));
  } catch (py::error_already_set& e) {
    // Only "these are not real numbers" (a ragged list, a string entry) becomes this TypeError;
    // MemoryError, KeyboardInterrupt or an error raised by the object's __array__ propagate
    // unchanged.
    if (!e.matches(PyExc_TypeError) && !e.matches(PyExc_ValueError)) throw;
    throw py::type_error(what + " must be an array of real numbers (float64), and " +
                         py::repr(obj).cast<std::string>().substr(0, 80) + " cannot be converted");
  }
}

Stack as_stack(const py::handle& obj, const std::string& what, py::ssize_t rows, py::ssize_t cols) {
  Stack s{.array = as_double_array(obj, what)};
  const py::ssize_t item_dims = rows == 1 ? 1 : 2;
  const py::array& a = s.array;
  auto tail_matches = [&](py::ssize_t first) {
    return item_dims == 1 ? a.shape(first) == cols
                          : a.shape(first) == rows && a.shape(first + 1) == cols;
  };
  if (a.ndim() == item_dims && tail_matches(0)) {
    s.batched = false;
  } else if (a.ndim() == item_dims + 1 && tail_matches(1)) {
    s.batched = true;
    s.count = a.shape(0);
  } else {
    const std::string batch = rows == 1 ? "(N, " + std::to_string(cols) + ")"
                                        : "(N, " + item_shape_text(rows, cols).substr(1);
    throw py::value_error(what + " must have shape " + item_shape_text(rows, cols) + " or " +
                          batch + ", got " + shape_text(a));
  }
  s.item_size = rows * cols;
  require_finite(s.array, what);
  return s;
}

void require_same_count(const Stack& a, const std::string& what_a, const Stack& b,
                        const std::string& what_b) {
  if (a.batched != b.batched || a.count != b.count)
    throw py::value_error(what_b + " must have the same batch shape as " + what_a + " (" +
                          (a.batched ? std::to_string(a.count) + " items" : "one item") +
                          "), got " +
                          (b.batched ? std::to_string(b.count) + " items" : "one item"));
}

const Stack& common_batch(std::initializer_list<std::pair<const Stack*, const char*>> args) {
  const std::pair<const Stack*, const char*>* batch = args.begin();
  for (const auto& a : args) {
    if (!a.first->batched) continue;
    if (!batch->first->batched) {
      batch = &a;
    } else if (a.first->count != batch->first->count) {
      throw py::value_error(
          std::string(a.second) + " has " + std::to_string(a.first->count) + " items and " +
          batch->second + " " + std::to_string(batch->first->count) +
          ": a batch argument must have the same N as the others (or be one item)");
    }
  }
  return *batch->first;
}

Pose pose_at(const Stack& s, py::ssize_t i, const std::string& what) {
  const double* m = s.item(i);
  if (m[12] != 0 || m[13] != 0 || m[14] != 0 || m[15] != 1)
    throw py::value_error(what + (s.batched ? "[" + std::to_string(i) + "]" : "") +
                          " must be a homogeneous transform: its bottom row must be (0, 0, 0, 1)");
  Pose X;
  X.matrix() = Eigen::Map<const Eigen::Matrix<double, 4, 4, Eigen::RowMajor>>(m);
  return X;
}

DoubleArray result_like(const Stack& s, py::ssize_t rows, py::ssize_t cols) {
  std::vector<py::ssize_t> shape;
  if (s.batched) shape.push_back(s.count);
  if (rows != 1) shape.push_back(rows);
  shape.push_back(cols);
  return DoubleArray(shape);
}

void require_finite_result(const DoubleArray& result, const std::string& what) {
  const double* p = result.data();
  for (py::ssize_t k = 0; k < result.size(); ++k)
    if (!std::isfinite(p[k]))
      throw py::value_error(what + ": the result is not finite (an input too large?) at " +
                            index_text(result, k));
}

}  // namespace puma::python

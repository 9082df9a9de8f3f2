// puma560.Model: construction, the data it carries, forward kinematics and the Jacobian.
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "puma560/kinematics/jacobian.hpp"

namespace puma::python {

namespace {

JacobianFrame frame_from(const std::string& name) {
  if (name == "base") return JacobianFrame::base;
  if (name == "tool") return JacobianFrame::tool;
  throw py::value_error("frame must be 'base' (frame 0) or 'tool' (frame E), got '" + name + "'");
}

JacobianPoint point_from(const std::string& name) {
  if (name == "tool") return JacobianPoint::tool;
  if (name == "wrist") return JacobianPoint::wrist;
  throw py::value_error(
      "point must be 'tool' (origin of frame E) or 'wrist' (the wrist centre), "
      "got '" +
      name + "'");
}

ModelHandle with_options(const ModelHandle& h, std::optional<double> tool_length_m,
                         std::optional<bool> motor_inertia, std::optional<bool> friction) {
  ModelHandle out = h;
  if (tool_length_m) {
    // The range of `puma --tool` and of the model file's tool_length_m.
    constexpr double kMaxToolLength_m = 5.0;
    if (!std::isfinite(*tool_length_m))
      throw py::value_error(
          "tool_length_m: " + py::repr(py::float_(*tool_length_m)).cast<std::string>() +
          " is not a finite number");
    if (std::abs(*tool_length_m) > kMaxToolLength_m)
      throw py::value_error("tool_length_m: expected a length in [-5, 5] m, got " +
                            py::repr(py::float_(*tool_length_m)).cast<std::string>());
    out.kinematics = kinematic_parameters(h.data, *tool_length_m);  // ValueError when not finite
    out.dynamics.kinematics = out.kinematics;
  }
  if (motor_inertia) out.dynamics.options.include_rotor_inertia = *motor_inertia;
  if (friction) out.dynamics.options.include_friction = *friction;
  return out;
}

// A path argument (str, bytes or os.PathLike) as the file system's path; ValueError for an
// embedded NUL byte, which the C library would silently cut the name at.
std::filesystem::path path_argument(const py::object& path, const char* what) {
  const py::str text = py::module_::import("os").attr("fsdecode")(path);  // TypeError if not a path
  if (text.attr("__contains__")(py::str("\0", 1)).cast<bool>())
    throw py::value_error(std::string(what) + ": embedded null byte in " +
                          py::repr(text).cast<std::string>());
  return text.cast<std::filesystem::path>();
}

py::array_t<double> joint_array(const JointVector& v) {
  py::array_t<double> a(kDof);
  for (int i = 0; i < kDof; ++i) a.mutable_at(i) = v[i];
  return a;
}

py::array_t<double> fk(const ModelHandle& h, const py::object& q_obj) {
  const Stack q = joint_stack(q_obj, "q");
  DoubleArray out = result_like(q, 4, 4);
  double* out_data = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < q.count; ++i)
      store(out_data, i, forward_kinematics(h.kinematics, joint_vector_at(q, i)).matrix());
  }
  require_finite_result(out, "fk");
  return out;
}

// X_0i for i = 1..6 and X_0E, stacked: (7, 4, 4) or (N, 7, 4, 4).
py::array_t<double> frames(const ModelHandle& h, const py::object& q_obj) {
  const Stack q = joint_stack(q_obj, "q");
  std::vector<py::ssize_t> shape;
  if (q.batched) shape.push_back(q.count);
  for (py::ssize_t d : {py::ssize_t{kDof + 1}, py::ssize_t{4}, py::ssize_t{4}}) shape.push_back(d);
  DoubleArray out(shape);
  double* out_data = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < q.count; ++i) {
      const LinkFrames f = link_frames(h.kinematics, joint_vector_at(q, i));
      for (int k = 0; k <= kDof; ++k) store(out_data, i * (kDof + 1) + k, f.X_0i[k].matrix());
    }
  }
  require_finite_result(out, "frames");
  return out;
}

py::array_t<double> jacobian(const ModelHandle& h, const py::object& q_obj,
                             const std::string& frame_name, const std::string& point_name) {
  const Stack q = joint_stack(q_obj, "q");
  const JacobianFrame frame = frame_from(frame_name);
  const JacobianPoint point = point_from(point_name);
  DoubleArray out = result_like(q, kDof, kDof);
  double* out_data = out.mutable_data();
  {
    py::gil_scoped_release release;
    for (py::ssize_t i = 0; i < q.count; ++i)
      store(out_data, i, geometric_jacobian(h.kinematics, joint_vector_at(q, i), point, frame));
  }
  require_finite_result(out, "jacobian");
  return out;
}

}  // namespace

void bind_model(py::module_& m, py::class_<ModelHandle>& model) {
  model
      .def_static(
          "default", [] { return ModelHandle(default_model()); },
          "The model embedded at build time (lib/puma560/model/puma560_akb.json: AKB 1986 "
          "inertial parameters), tool length l6 = 0 m.")
      .def_static(
          "load",
          [](const py::object& path) {
            return ModelHandle(load_model_file(path_argument(path, "path").string()));
          },
          py::arg("path"),
          "Reads and validates a model data file (format puma560-model/1). Raises ModelError "
          "naming the file, the key and the expected range, as `puma --model` does.")
      .def(
          "with_options", &with_options, py::kw_only(), py::arg("tool_length_m") = py::none(),
          py::arg("motor_inertia") = py::none(), py::arg("friction") = py::none(),
          R"(A copy with the tool length l6 [m] (as `puma --tool`: finite, in [-5, 5] m), the reflected rotor inertias
Jm G^2 in A(q) and the inverse dynamics (motor_inertia; `puma dyn --no-motor-inertia` is
False) or the joint friction (1.80) in the inverse dynamics (friction; `--no-friction` is
False) changed; None keeps the current setting.)")
      .def("__repr__",
           [](const ModelHandle& h) {
             auto py_bool = [](bool b) { return std::string(b ? "True" : "False"); };
             return "Model(origin='" + h.data.origin + "', tool_length_m=" +
                    py::repr(py::float_(h.kinematics.tool_length_m)).cast<std::string>() +
                    ", motor_inertia=" + py_bool(h.dynamics.options.include_rotor_inertia) +
                    ", friction=" + py_bool(h.dynamics.options.include_friction) + ")";
           })
      .def_property_readonly("name", [](const ModelHandle& h) { return h.data.name; })
      .def_property_readonly(
          "origin", [](const ModelHandle& h) { return h.data.origin; },
          "The file the model was read from, or '<embedded puma560_akb.json>'.")
      .def_property_readonly(
          "tool_length_m", [](const ModelHandle& h) { return h.kinematics.tool_length_m; },
          "l6 [m]: frame E is frame 6 moved by l6 along z6.")
      .def_property_readonly(
          "motor_inertia",
          [](const ModelHandle& h) { return h.dynamics.options.include_rotor_inertia; })
      .def_property_readonly(
          "friction", [](const ModelHandle& h) { return h.dynamics.options.include_friction; })
      .def_property_readonly(
          "gravity_m_s2", [](const ModelHandle& h) { return h.data.gravity_m_s2; },
          "|g| [m/s^2], acting along -z0.")
      .def_property_readonly(
          "lower_limits_rad",
          [](const ModelHandle& h) { return joint_array(h.data.lower_limits_rad()); })
      .def_property_readonly(
          "upper_limits_rad",
          [](const ModelHandle& h) { return joint_array(h.data.upper_limits_rad()); })
      .def_property_readonly(
          "torque_limits_N_m",
          [](const ModelHandle& h) { return joint_array(h.data.torque_limits_N_m()); },
          "Link-side peak joint torques [N m].")
      .def("fk", &fk, py::arg("q"),
           R"(Forward kinematics, closed form (1.11)-(1.13): X_0E, the pose of the tool frame E in
the base frame 0, as a 4x4 homogeneous transform (rotation R_0E, position p_0E in m).

q: joint angles [rad], shape (6,) -> (4, 4), or a batch (N, 6) -> (N, 4, 4) computed in C++
with the GIL released.)")
      .def(
          "frames", &frames, py::arg("q"),
          R"(The link frames by the modified-DH product (1.10): X_01 .. X_06 and X_0E, shape (7, 4, 4)
(or (N, 7, 4, 4) for q of shape (N, 6)); their translations are the joint origins [m] (for
stick figures).)")
      .def(
          "jacobian", &jacobian, py::arg("q"), py::kw_only(), py::arg("frame") = "base",
          py::arg("point") = "tool",
          R"(The geometric Jacobian (1.70), moved to the tool point by (1.68): [v_P; omega] = J q_dot,
rows (vx vy vz [m/s per rad/s], wx wy wz [rad/s per rad/s]), columns joints 1..6.

frame: 'base' (frame 0) or 'tool' (frame E), the frame both halves are expressed in.
point: 'tool' (origin of frame E) or 'wrist' (the wrist centre, origin of frames 4-6).
q: shape (6,) -> (6, 6), or (N, 6) -> (N, 6, 6) (GIL released).)");
  m.def(
      "qz", [] { return joint_array(qz()); }, "The zero configuration (rad).");
  m.def(
      "qr", [] { return joint_array(qr()); }, "(0, -pi/2, pi/2, 0, 0, 0) rad: arm up.");
  m.def(
      "qstretch", [] { return joint_array(qstretch()); },
      "(0, 0, pi/2, 0, 0, 0) rad: arm stretched along x0.");
}

}  // namespace puma::python

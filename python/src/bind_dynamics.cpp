// puma560.Model's dynamics, (1.77)-(1.83): inverse dynamics by recursive Newton-Euler, the
// joint-space inertia A(q), the Christoffel-consistent Coriolis matrix C(q, qd), the gravity
// torques g(q), the forward dynamics and the regressor Y of the inertial parameters.
#include <optional>
#include <string>
#include <vector>

#include <pybind11/stl.h>

#include "arrays.hpp"
#include "bindings.hpp"
#include "puma560/dynamics/coriolis.hpp"
#include "puma560/dynamics/forward_dynamics.hpp"
#include "puma560/dynamics/inverse_dynamics.hpp"
#include "puma560/dynamics/joint_space_inertia.hpp"
#include "puma560/dynamics/regressor.hpp"

namespace puma::python {

namespace {

std::optional<Stack> optional_joint_stack(const py::object& obj, const char* what) {
  if (obj.is_none()) return std::nullopt;
  return joint_stack(obj, what);
}

// The Python method of a dynamics function f(q, qd, third [, F_e]) of the library, overloaded
// without and with the tool wrench: the inverse dynamics (third = qdd) or the forward dynamics
// (third = tau). Each argument is one vector or a batch; `third_name` names the third in the
// errors, `what` the function.
using StateFunction = JointVector (*)(const DynamicModel&, const JointVector&, const JointVector&,
                                      const JointVector&);
using StateAndWrenchFunction = JointVector (*)(const DynamicModel&, const JointVector&,
                                               const JointVector&, const JointVector&,
                                               const ToolWrench&);
auto state_and_wrench_method(const char* what, const char* third_name, StateFunction f,
                             StateAndWrenchFunction f_with_wrench) {
  return [=](const ModelHandle& h, const py::object& q_obj, const py::object& qd_obj,
             const py::object& third_obj, const py::object& wrench_obj) {
    const Stack q = joint_stack(q_obj, "q"), qd = joint_stack(qd_obj, "qd"),
                third = joint_stack(third_obj, third_name);
    const std::optional<Stack> F = optional_joint_stack(wrench_obj, "wrench");
    const Stack& n =
        F ? common_batch({{&q, "q"}, {&qd, "qd"}, {&third, third_name}, {&*F, "wrench"}})
          : common_batch({{&q, "q"}, {&qd, "qd"}, {&third, third_name}});
    return evaluate(n, 1, kDof, what, [&](py::ssize_t i) {
      const JointVector a = joint_vector_at(q, i), b = joint_vector_at(qd, i),
                        c = joint_vector_at(third, i);
      return F ? f_with_wrench(h.dynamics, a, b, c, joint_vector_at(*F, i))
               : f(h.dynamics, a, b, c);
    });
  };
}

DoubleArray inertia_py(const ModelHandle& h, const py::object& q_obj) {
  const Stack q = joint_stack(q_obj, "q");
  return evaluate(q, kDof, kDof, "inertia", [&](py::ssize_t i) {
    return joint_space_inertia(h.dynamics, joint_vector_at(q, i));
  });
}

DoubleArray gravity_py(const ModelHandle& h, const py::object& q_obj) {
  const Stack q = joint_stack(q_obj, "q");
  return evaluate(q, 1, kDof, "gravity",
                  [&](py::ssize_t i) { return gravity_torque(h.dynamics, joint_vector_at(q, i)); });
}

DoubleArray coriolis_py(const ModelHandle& h, const py::object& q_obj, const py::object& qd_obj) {
  const Stack q = joint_stack(q_obj, "q"), qd = joint_stack(qd_obj, "qd");
  const Stack& n = common_batch({{&q, "q"}, {&qd, "qd"}});
  return evaluate(n, kDof, kDof, "coriolis_matrix", [&](py::ssize_t i) {
    return coriolis_matrix(h.dynamics, joint_vector_at(q, i), joint_vector_at(qd, i));
  });
}

// Friction (1.80) is not linear in the 66 inertial parameters: with it on, Y chi could not be
// the model's inverse dynamics, so the regressor is refused rather than silently partial.
void require_no_friction(const ModelHandle& h, const char* what) {
  if (h.dynamics.options.include_friction)
    throw py::value_error(std::string(what) +
                          ": the model's friction is on, and friction is not among the 66 "
                          "inertial parameters: use model.with_options(friction=False)");
}

// Parameter k is link k / 11's reflected rotor inertia Ia (the last of each link's 11).
bool is_rotor_inertia(int k) { return k % kParametersPerLink == kParametersPerLink - 1; }

DoubleArray regressor_py(const ModelHandle& h, const py::object& q_obj, const py::object& qd_obj,
                         const py::object& qdd_obj) {
  require_no_friction(h, "regressor");
  const Stack q = joint_stack(q_obj, "q"), qd = joint_stack(qd_obj, "qd"),
              qdd = joint_stack(qdd_obj, "qdd");
  const Stack& n = common_batch({{&q, "q"}, {&qd, "qd"}, {&qdd, "qdd"}});
  const bool rotor = h.dynamics.options.include_rotor_inertia;
  return evaluate(n, kDof, kParameterCount, "regressor", [&](py::ssize_t i) {
    Regressor Y = regressor(h.dynamics, joint_vector_at(q, i), joint_vector_at(qd, i),
                            joint_vector_at(qdd, i));
    if (!rotor)  // the model has no rotor inertia: the Ia do not enter its dynamics
      for (int k = 0; k < kParameterCount; ++k)
        if (is_rotor_inertia(k)) Y.col(k).setZero();
    return Y;
  });
}

py::array_t<double> parameters_py(const ModelHandle& h) {
  ParameterVector chi = parameter_vector(h.dynamics);
  if (!h.dynamics.options.include_rotor_inertia)
    for (int k = 0; k < kParameterCount; ++k)
      if (is_rotor_inertia(k)) chi[k] = 0;
  return py::array_t<double>(kParameterCount, chi.data());
}

constexpr const char* kBatchNote =
    "\n\nEach argument is one vector (6,) or a batch (N, 6) (a single vector is used for every "
    "item of a batch); a batch gives a leading N axis, computed in C++ with the GIL released. "
    "NaN or infinite input: ValueError.";

std::string doc(const char* text) { return std::string(text) + kBatchNote; }

}  // namespace

void bind_dynamics(py::module_& m, py::class_<ModelHandle>& model) {
  model
      .def("inverse_dynamics",
           state_and_wrench_method("inverse_dynamics", "qdd", &inverse_dynamics, &inverse_dynamics),
           py::arg("q"), py::arg("qd"), py::arg("qdd"), py::arg("wrench") = py::none(),
           doc("Joint torques Gamma [N m] = A(q) qdd + C(q, qd) qd + g(q) + tau_f(qd) [+ J_0E^T "
               "F_e] "
               "by recursive Newton-Euler, (1.79)-(1.83). q [rad], qd [rad/s], qdd [rad/s^2]; "
               "wrench: F_e, the wrench the tool exerts on the environment at the origin of frame "
               "E, in frame 0, (fx, fy, fz [N], mx, my, mz [N m]). Rotor inertia and friction per "
               "the model's options (with_options).")
               .c_str())
      .def("inertia", &inertia_py, py::arg("q"),
           doc("The joint-space inertia A(q) [kg m^2] (composite rigid bodies), 6x6, with the "
               "reflected rotor inertias Jm G^2 on the diagonal when the model's motor_inertia is "
               "on.")
               .c_str())
      .def("coriolis_matrix", &coriolis_py, py::arg("q"), py::arg("qd"),
           doc("C(q, qd) [kg m^2/s] from the Christoffel symbols of A(q): C qd is the velocity "
               "term of (1.79) and A_dot - 2C is skew-symmetric.")
               .c_str())
      .def("gravity", &gravity_py, py::arg("q"),
           doc("g(q) [N m]: the torques that hold the arm still against gravity (|g| of the "
               "model along -z0).")
               .c_str())
      .def("forward_dynamics",
           state_and_wrench_method("forward_dynamics", "tau", &forward_dynamics, &forward_dynamics),
           py::arg("q"), py::arg("qd"), py::arg("tau"), py::arg("wrench") = py::none(),
           doc("qdd [rad/s^2] = A^-1 (tau - H(q, qd) - J_0E^T F_e), (1.78). tau [N m]; wrench as "
               "in inverse_dynamics.")
               .c_str())
      .def("regressor", &regressor_py, py::arg("q"), py::arg("qd"), py::arg("qdd"),
           doc("Y(q, qd, qdd), 6x66: inverse_dynamics = Y @ parameters(), for the model's "
               "motor_inertia either way (off: the Ia columns are zero). Friction is not linear "
               "in these parameters: a model with friction on raises ValueError (use "
               "with_options(friction=False)). Parameter k is named parameter_names()[k].")
               .c_str())
      .def("parameters", &parameters_py,
           "chi (66,): per link (m [kg], hx, hy, hz [kg m], Ixx, Ixy, Ixz, Iyy, Iyz, Izz [kg m^2] "
           "about the link-frame origin, Ia = Jm G^2 [kg m^2]; Ia = 0 when the model's "
           "motor_inertia is off).");
  m.def(
      "parameter_names",
      [] {
        std::vector<std::string> names;
        for (int k = 0; k < kParameterCount; ++k) names.push_back(parameter_name(k));
        return names;
      },
      "The names of the 66 inertial parameters, e.g. 'link 3 Iyy'.");
}

}  // namespace puma::python

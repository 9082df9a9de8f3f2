// The compiled extension puma560._puma560 (the package puma560/__init__.py re-exports it).
#include "bindings.hpp"

#include "puma560/model/build_info.hpp"
#include "puma560/scenario/scenario.hpp"

namespace puma::python {

ModelHandle::ModelHandle(Model m)
    : data(std::move(m)), kinematics(kinematic_parameters(data)), dynamics(dynamic_model(data)) {}

}  // namespace puma::python

PYBIND11_MODULE(_puma560, m) {
  namespace py = pybind11;
  using puma::python::ModelHandle;
  m.doc() =
      "The PUMA 560 model, kinematics, dynamics, inverse kinematics and the hybrid force/position "
      "simulator of the puma560 C++ library, on numpy float64 arrays (SI units: m, rad, s, kg, N).";
  m.attr("__version__") = std::string(puma::build_version());
  // Errors in data files: the library's messages (file, key, expected range), as ValueError
  // subclasses.
  py::register_exception<puma::ModelError>(m, "ModelError", PyExc_ValueError);
  py::register_exception<puma::ScenarioError>(m, "ScenarioError", PyExc_ValueError);
  py::class_<ModelHandle> model(m, "Model", R"(The PUMA 560 model data (modified-DH table, tool,
inertial, motor and friction parameters, joint and torque limits) with its kinematic and
dynamic forms. Frames: 0 the base (z0 up, gravity along -z0), E the tool frame (frame 6
moved by l6 along z6). Build it with Model.default() or Model.load(path).)");
  puma::python::bind_model(m, model);
  puma::python::bind_ik(m, model);
  puma::python::bind_dynamics(m, model);
  puma::python::bind_scenario(m);
}

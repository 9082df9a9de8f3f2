// The compiled extension puma560._puma560 (the package puma560/__init__.py re-exports it).
#include "bindings.hpp"

#include <cstring>
#include <exception>

#include "puma560/model/build_info.hpp"
#include "puma560/scenario/scenario.hpp"

namespace puma::python {

ModelHandle::ModelHandle(Model m)
    : data(std::move(m)), kinematics(kinematic_parameters(data)), dynamics(dynamic_model(data)) {}

namespace {

// The library's messages echo bytes from the input (a file name, a JSON parser's "last read"),
// which need not be UTF-8: pybind11's own translation then fails to make a str and raises the
// exception with no message. Decoded here with the bad bytes as \xNN escapes instead.
void set_error(PyObject* type, const char* what) {
  PyObject* text =
      PyUnicode_DecodeUTF8(what, static_cast<Py_ssize_t>(std::strlen(what)), "backslashreplace");
  if (text == nullptr) {  // out of memory: that error stands
    return;
  }
  PyErr_SetObject(type, text);
  Py_DECREF(text);
}

}  // namespace

void register_errors(py::module_& m) {
  // Errors in data files: the library's messages (file, key, expected range), as ValueError
  // subclasses. The type objects live as long as the interpreter (one reference kept).
  static PyObject* model_error =
      py::exception<ModelError>(m, "ModelError", PyExc_ValueError).inc_ref().ptr();
  static PyObject* scenario_error =
      py::exception<ScenarioError>(m, "ScenarioError", PyExc_ValueError).inc_ref().ptr();
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ModelError& e) {
      set_error(model_error, e.what());
    } catch (const ScenarioError& e) {
      set_error(scenario_error, e.what());
    }
  });
}

}  // namespace puma::python

PYBIND11_MODULE(_puma560, m) {
  namespace py = pybind11;
  using puma::python::ModelHandle;
  m.doc() =
      "The PUMA 560 model, kinematics, dynamics, inverse kinematics and the hybrid force/position "
      "simulator of the puma560 C++ library, on numpy float64 arrays (SI units: m, rad, s, kg, N).";
  m.attr("__version__") = std::string(puma::build_version());
  puma::python::register_errors(m);
  py::class_<ModelHandle> model(m, "Model", R"(The PUMA 560 model data (modified-DH table, tool,
inertial, motor and friction parameters, joint and torque limits) with its kinematic and
dynamic forms. Frames: 0 the base (z0 up, gravity along -z0), E the tool frame (frame 6
moved by l6 along z6). Build it with Model.default() or Model.load(path).)");
  puma::python::bind_model(m, model);
  puma::python::bind_ik(m, model);
  puma::python::bind_dynamics(m, model);
  puma::python::bind_scenario(m);
}

// What the binding files share: the Python-side model (the data, its kinematic and dynamic
// forms, built once) and one registration function per topic, each in its own file so that the
// heavy pybind11 code compiles in parallel.
#pragma once

#include <pybind11/pybind11.h>

#include "puma560/dynamics/dynamic_model.hpp"
#include "puma560/kinematics/kinematic_parameters.hpp"
#include "puma560/model/model.hpp"

namespace puma::python {

namespace py = pybind11;

// puma560.Model: immutable; the with_options() copies change the tool or the dynamics switches.
struct ModelHandle {
  Model data;
  KinematicParameters kinematics;  // with the tool length l6 in use
  DynamicModel dynamics;           // its kinematics are `kinematics`

  // From model data, with its own tool length and the library's dynamics defaults (reflected
  // rotor inertia and friction on, smooth sign): what `puma dyn` uses without flags.
  explicit ModelHandle(Model m);
};

void bind_model(py::module_& m, py::class_<ModelHandle>& model);     // bind_model.cpp
void bind_ik(py::module_& m, py::class_<ModelHandle>& model);        // bind_ik.cpp
void bind_dynamics(py::module_& m, py::class_<ModelHandle>& model);  // bind_dynamics.cpp
void bind_scenario(py::module_& m);                                  // bind_scenario.cpp

}  // namespace puma::python

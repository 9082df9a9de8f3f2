# The Python module puma560 (issue 21): pybind11 bindings of the library's model, kinematics,
# dynamics, inverse kinematics and scenario/experiment layers, numpy float64 arrays in and out.
#
#   build tree: <build>/python/puma560/        (PYTHONPATH=<build>/python)
#   installed:  <prefix>/lib/python3/dist-packages/puma560/   (Debian's layout)
#
# The compiled extension is puma560/_puma560*.so; puma560/__init__.py re-exports it and adds the
# pure-Python helpers; _puma560.pyi is its type stub (py.typed marks the package as typed).

# The interpreter the Debian packages of tools/setup are for (python3-numpy, python3-pykdl, ...):
# /usr/bin/python3, even when another python3 comes first on the PATH (pyenv, a venv).
# Override with -DPython_EXECUTABLE=...
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the puma560 module")
endif()
set(PYBIND11_FINDPYTHON ON)
find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)
# For the tests and examples (python/tests, examples/): the interpreter the module is built for.
set(PUMA_PYTHON_EXECUTABLE ${Python_EXECUTABLE} CACHE INTERNAL "")

# One file a topic, each small: the pybind11 headers are heavy, so the files compile in parallel.
# NO_EXTRAS: no link-time optimisation (it would re-optimise the whole module at link time).
pybind11_add_module(_puma560 MODULE NO_EXTRAS
  src/module.cpp
  src/arrays.cpp
  src/bind_model.cpp
  src/bind_ik.cpp
  src/bind_dynamics.cpp
  src/bind_scenario.cpp
  # The one thread pool of the project (analysis/common/parallel.hpp), for simulate_many().
  ${PROJECT_SOURCE_DIR}/analysis/common/parallel.cpp)
target_include_directories(_puma560 PRIVATE ${PROJECT_SOURCE_DIR}/analysis/common)
find_package(Threads REQUIRED)
target_link_libraries(_puma560 PRIVATE puma560::puma560 Threads::Threads)
target_precompile_headers(_puma560 PRIVATE <pybind11/pybind11.h> <pybind11/numpy.h>
                          <pybind11/stl.h> <Eigen/Core> <Eigen/Geometry>)
pybind11_strip(_puma560)

set(PUMA_PYTHON_BUILD_DIR ${PROJECT_BINARY_DIR}/python/puma560)
set_target_properties(_puma560 PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PUMA_PYTHON_BUILD_DIR})
set(PUMA_PYTHON_FILES __init__.py _puma560.pyi py.typed)
foreach(f IN LISTS PUMA_PYTHON_FILES)
  configure_file(puma560/${f} ${PUMA_PYTHON_BUILD_DIR}/${f} COPYONLY)
endforeach()

# Debian's layout for a prefix: <prefix>/lib/python3/dist-packages (what /usr/lib/python3's
# interpreter searches, and what a user puts on PYTHONPATH for another prefix).
set(PUMA_INSTALL_PYTHONDIR lib/python3/dist-packages/puma560 CACHE STRING
    "Where cmake --install puts the Python package, relative to the prefix")
install(TARGETS _puma560 LIBRARY DESTINATION ${PUMA_INSTALL_PYTHONDIR} COMPONENT python)
list(TRANSFORM PUMA_PYTHON_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/puma560/)
install(FILES ${PUMA_PYTHON_FILES} DESTINATION ${PUMA_INSTALL_PYTHONDIR} COMPONENT python)

cmake_minimum_required(VERSION 3.25)
project(puma560 VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "PUMA 560 model, hybrid force/position control and verification")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# Every executable (the CLI, analysis programs, tests, benchmarks) lands in build/bin.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)

option(PUMA_BUILD_TESTS "Build the unit, property and golden tests" ON)
option(PUMA_BUILD_BENCHMARKS "Build the Google Benchmark comparisons against KDL" ON)
option(PUMA_BUILD_PYTHON "Build the Python module puma560 (pybind11, python/)" ON)

add_compile_options(-Wall -Wextra -Wpedantic)

include(GNUInstallDirs)
# Installed headers keep the include layout of the code: <prefix>/include/puma560/<topic>/*.hpp.
set(PUMA_INSTALL_INCLUDEDIR ${CMAKE_INSTALL_INCLUDEDIR}/puma560)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(fmt 9.1 REQUIRED)

# The commit the binaries were built from, for `puma --version` and report provenance.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE PUMA_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET)
if(NOT PUMA_GIT_COMMIT)
  set(PUMA_GIT_COMMIT "unknown")
endif()

add_subdirectory(lib)
add_subdirectory(tools/cli)
add_subdirectory(analysis)
if(PUMA_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# cmake --install: library, headers, CMake package, data file, programs (cmake/puma560Install.cmake).
include(cmake/puma560Install.cmake)

if(PUMA_BUILD_TESTS)
  enable_testing()
  # puma_test_timeout(): explicit time limits, scaled under the sanitizers.
  include(cmake/puma560TestTimeouts.cmake)
  add_subdirectory(tests)
  # The installed tree used by a downstream project (find_package(puma560)), and the bad-input
  # contract of every installed program (README.md, "Bad input").
  add_subdirectory(tests/package)
  add_subdirectory(tests/bad_input)
  if(PUMA_BUILD_PYTHON)
    add_subdirectory(python/tests)  # the pytest suite (label python)
    add_subdirectory(examples)      # the Python examples and notebook, run as tests
  endif()
endif()

if(PUMA_BUILD_BENCHMARKS)
  add_subdirectory(tools/bench)
endif()

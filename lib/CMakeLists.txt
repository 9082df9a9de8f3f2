# The puma560 library: model data, kinematics, dynamics, environment, trajectory, control,
# simulation, one algorithm a file. Its headers live under lib/puma560/<topic>/ and are included
# with the project prefix, #include "puma560/<topic>/<file>.hpp", in the tree and once installed.

# Embed the model data file at build time so every binary runs anywhere.
set(PUMA_MODEL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/puma560/model/puma560_akb.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PUMA_MODEL_FILE})
file(READ ${PUMA_MODEL_FILE} PUMA_MODEL_JSON)
configure_file(puma560/model/embedded_model.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp @ONLY)
configure_file(puma560/model/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)

# One algorithm a file, one folder a topic: every lib/puma560/<topic>/*.cpp is part of the library.
file(GLOB PUMA_LIBRARY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/puma560/*/*.cpp)
add_library(puma560 ${PUMA_LIBRARY_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_library(puma560::puma560 ALIAS puma560)
target_include_directories(puma560 PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# nlohmann_json is header-only and used by .cpp files only: BUILD_INTERFACE keeps it out of the
# exported link interface (a static library's private deps are otherwise exported as
# $<LINK_ONLY:...>, which would make every downstream project find nlohmann_json for nothing).
# {fmt} (the number formats of lib/puma560/output/number_format.cpp) likewise, header-only so
# that nothing of it is left to link downstream.
target_link_libraries(puma560 PUBLIC Eigen3::Eigen
                      PRIVATE $<BUILD_INTERFACE:nlohmann_json::nlohmann_json>
                              $<BUILD_INTERFACE:fmt::fmt-header-only>)
# The public headers use C++20 (std::span in lib/puma560/sim): consumers inherit the standard.
target_compile_features(puma560 PUBLIC cxx_std_20)
# The source tree, the build-tree programs' default data folder (lib/puma560/model/data_directory.cpp).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/puma560/model/data_directory.cpp PROPERTIES
                            COMPILE_DEFINITIONS PUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_precompile_headers(puma560 PRIVATE <Eigen/Core> <Eigen/Geometry> <Eigen/Cholesky>
                          <Eigen/Eigenvalues> <Eigen/SVD>)
# The version and commit are in the generated build_info.cpp (not compile definitions, which
# would recompile every file of every target at each new commit).
# The Python module (python/) links this static library into a shared object: its code must be
# position-independent. -fno-semantic-interposition keeps the inlining of a non-PIC build (the
# library's own calls cannot be interposed by another shared object).
if(PUMA_BUILD_PYTHON)
  set_target_properties(puma560 PROPERTIES POSITION_INDEPENDENT_CODE ON)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(puma560 PRIVATE -fno-semantic-interposition)
  endif()
endif()

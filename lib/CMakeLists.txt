# The puma560 library: model data, kinematics (later: dynamics, environment, trajectory,
# control, sim), one algorithm a file.

# Embed the model data file at build time so every binary runs anywhere.
set(PUMA_MODEL_FILE ${CMAKE_CURRENT_SOURCE_DIR}/model/puma560_akb.json)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PUMA_MODEL_FILE})
file(READ ${PUMA_MODEL_FILE} PUMA_MODEL_JSON)
configure_file(model/embedded_model.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp @ONLY)
configure_file(model/build_info.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp @ONLY)

# One algorithm a file, one folder a topic: every lib/<topic>/*.cpp is part of the library.
file(GLOB PUMA_LIBRARY_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/*.cpp)
add_library(puma560 ${PUMA_LIBRARY_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/embedded_model.cpp
            ${CMAKE_CURRENT_BINARY_DIR}/build_info.cpp)
add_library(puma560::puma560 ALIAS puma560)
target_include_directories(puma560 PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>)
target_link_libraries(puma560 PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
target_precompile_headers(puma560 PRIVATE <Eigen/Core> <Eigen/Geometry> <Eigen/Cholesky>
                          <Eigen/Eigenvalues> <Eigen/SVD>)
# The version and commit are in the generated build_info.cpp (not compile definitions, which
# would recompile every file of every target at each new commit).

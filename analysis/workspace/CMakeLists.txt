# workspace: reachable wrist-centre and tool positions of the PUMA 560 under its joint limits,
# their boundaries (CGAL alpha shapes and convex hulls), areas and volumes against analytic
# references, the dexterous region and the distance to singularity. The computations are a
# small library (workspace_lib) so the tests (tests/analysis/workspace) can call them; main.cpp
# parses options and writes the files. CGAL is confined to alpha_shapes.cpp.
find_package(Threads REQUIRED)
# Debian's libcgal-dev: header-only CGAL 5 with GMP and MPFR (CGAL::CGAL).
find_package(CGAL 5.0 REQUIRED)

add_library(workspace_lib STATIC
  alpha_shapes.cpp
  analytic.cpp
  plots.cpp
  reachability.cpp
  report.cpp
  sampling.cpp
  workspace.cpp
)
target_include_directories(workspace_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(workspace_lib PUBLIC puma560 Threads::Threads
                      PRIVATE analysis_common CGAL::CGAL nlohmann_json::nlohmann_json)

add_executable(workspace main.cpp)
target_link_libraries(workspace PRIVATE workspace_lib analysis_common puma560)

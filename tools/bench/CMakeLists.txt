# puma_bench: Google Benchmark comparison of our closed-form kinematics and our dynamics
# against Orocos KDL (the peer named in SPEC.md). The KDL chain and the seeded states come
# from the test support sources, compiled in directly so the benchmark builds without
# PUMA_BUILD_TESTS.
find_package(benchmark REQUIRED)
find_package(orocos_kdl REQUIRED)

add_executable(puma_bench
  bench_kinematics.cpp
  bench_dynamics.cpp
  bench_simulation.cpp
  bench_control.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/control_laws.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/kdl_chain.cpp
  ${PROJECT_SOURCE_DIR}/tests/support/random_states.cpp)
target_include_directories(puma_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_include_directories(puma_bench SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_link_libraries(puma_bench PRIVATE puma560 ${orocos_kdl_LIBRARIES} benchmark::benchmark)
target_compile_definitions(puma_bench PRIVATE PUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The simulator's integrators, accuracy against cost on the thesis scenarios (issue 19;
# tools/bench/README.md, "Whole simulator runs"): a study program, not a benchmark.
add_executable(puma_integrator_study integrator_study.cpp)
target_link_libraries(puma_integrator_study PRIVATE puma560 fmt::fmt-header-only)

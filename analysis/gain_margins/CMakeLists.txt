# gain_margins: when does the force loop go unstable? The linear loop machinery (continuous and
# ZOH-sampled, eigenvalues, margins), the reduced point-mass loop with its Routh region, the
# linearisation of the implemented controller and plant about contact equilibria, the sweep over
# task points, k_e, model error and T_s, and the full-robot confirmation runs are a small library
# (gain_margins_lib) so the tests (tests/analysis/gain_margins) can call them; main.cpp parses
# the options, runs, prints and writes.
find_package(Threads REQUIRED)

add_library(gain_margins_lib STATIC
  linear_loop.cpp routh.cpp sensor_reading.cpp point_mass_loop.cpp robot_linearisation.cpp force_gain_scaling.cpp
  sweep.cpp confirmation.cpp report.cpp)
target_include_directories(gain_margins_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gain_margins_lib PUBLIC puma560 Threads::Threads PRIVATE analysis_common nlohmann_json::nlohmann_json)
target_compile_definitions(gain_margins_lib PUBLIC PUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(gain_margins main.cpp)
target_link_libraries(gain_margins PRIVATE gain_margins_lib analysis_common puma560)

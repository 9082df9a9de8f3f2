# control_comparison: every chapter-2 structure of lib/puma560/control on the thesis' planar and 3-D
# contact tasks, with the same trace metrics. The runs and metrics are a small library so
# the tests (tests/analysis/control_comparison) can cross-check them against lib/puma560/experiment.
find_package(Threads REQUIRED)

add_library(control_comparison_lib STATIC comparison.cpp comparison_report.cpp tuning.cpp)
target_include_directories(control_comparison_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(control_comparison_lib PUBLIC puma560 PRIVATE analysis_common nlohmann_json::nlohmann_json)

add_executable(control_comparison main.cpp)
target_link_libraries(control_comparison PRIVATE control_comparison_lib analysis_common puma560 Threads::Threads)

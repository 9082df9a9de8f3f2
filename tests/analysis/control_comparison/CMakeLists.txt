# control_comparison: the trace metrics cross-checked against lib/puma560/experiment's summary on the
# thesis controllers (test_metrics.cpp) and end-to-end runs of the built binary
# (test_control_comparison_program.cpp: smoke run, the rule in the files, --threads
# determinism, exit codes) and the tuning rule against the eigenvalues of the linearised
# closed loop of each structure (test_tuning.cpp).
puma_add_test(NAME control_comparison_tests LABELS analysis
  SOURCES test_metrics.cpp test_control_comparison_program.cpp test_tuning.cpp)
target_link_libraries(control_comparison_tests PRIVATE control_comparison_lib analysis_test_common nlohmann_json::nlohmann_json)
target_compile_definitions(control_comparison_tests PRIVATE
  CONTROL_COMPARISON_BINARY="$<TARGET_FILE:control_comparison>"
  PUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(control_comparison_tests control_comparison)

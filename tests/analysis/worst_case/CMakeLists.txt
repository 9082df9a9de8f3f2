# worst_case: the residual against independent paths (perturbed_model + inverse_dynamics, the
# real controller + plant, finite differences), the searches against a brute-force grid and
# against Ipopt on a constrained toy and on real states, the rigorous simulation bound on short
# runs, the impulse-response bound, and the program end to end.
puma_add_test(NAME worst_case_tests LABELS analysis
  SOURCES test_residual.cpp test_search.cpp test_cross_check.cpp test_worst_case_program.cpp)
target_link_libraries(worst_case_tests PRIVATE worst_case_lib analysis_test_common nlohmann_json::nlohmann_json)
target_compile_definitions(worst_case_tests PRIVATE WORST_CASE_BINARY="$<TARGET_FILE:worst_case>"
                                                   WORST_CASE_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")
add_dependencies(worst_case_tests worst_case)

# worst_case: the residual against independent paths (perturbed_model + inverse_dynamics, the
# real controller + plant, finite differences), the searches against a brute-force grid and
# against Ipopt on a constrained toy and on real states, the rigorous simulation bound on short
# runs, the impulse-response bound, and the program end to end.
puma_add_analysis_test(PROGRAM worst_case
  SOURCES test_residual.cpp test_search.cpp test_cross_check.cpp test_worst_case_program.cpp
  DEFINITIONS WORST_CASE_SCENARIOS="${PROJECT_SOURCE_DIR}/scenarios")

# control_comparison: the trace metrics cross-checked against lib/puma560/experiment's summary on the
# thesis controllers (test_metrics.cpp) and end-to-end runs of the built binary
# (test_control_comparison_program.cpp: smoke run, the rule in the files, --threads
# determinism, exit codes) and the tuning rule against the eigenvalues of the linearised
# closed loop of each structure (test_tuning.cpp).
puma_add_analysis_test(PROGRAM control_comparison
  SOURCES test_metrics.cpp test_control_comparison_program.cpp test_tuning.cpp)

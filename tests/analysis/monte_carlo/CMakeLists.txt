# monte_carlo: the quantiles against a hand-computed example, the shard syntax and the draw
# seeds (test_study_parts.cpp), a draw run the short way (with_model_error) against the
# scenario built the long way (test_draws.cpp), and end-to-end runs of the built binary on
# short runs of one experiment (test_monte_carlo_program.cpp: shards merged = one run byte for
# byte, --threads 1 = --threads 2, bad input and bad shards exit 2, a violated certified bound
# exits 1).
puma_add_analysis_test(PROGRAM monte_carlo
  SOURCES test_study_parts.cpp test_draws.cpp test_monte_carlo_program.cpp)

# lyapunov_check: the templated dynamics against lib/puma560/dynamics, the interval enclosures (sin/cos,
# A, g, Christoffel symbols over boxes, eigenvalue and norm bounds), the Slotine-Li regressor,
# the detectors (a wrong C, a flipped K_D sign), and the program end to end (smoke run,
# byte-identical JSON across thread counts, bad input).
puma_add_analysis_test(PROGRAM lyapunov_check
  SOURCES test_templated_dynamics.cpp test_intervals.cpp test_centred_forms.cpp test_detectors.cpp test_streams.cpp
          test_lyapunov_check_program.cpp)

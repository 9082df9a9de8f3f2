# lyapunov_check: the templated dynamics against lib/puma560/dynamics, the interval enclosures (sin/cos,
# A, g, Christoffel symbols over boxes, eigenvalue and norm bounds), the Slotine-Li regressor,
# the detectors (a wrong C, a flipped K_D sign), and the program end to end (smoke run,
# byte-identical JSON across thread counts, bad input).
puma_add_test(NAME lyapunov_check_tests LABELS analysis
  SOURCES test_templated_dynamics.cpp test_intervals.cpp test_centred_forms.cpp test_detectors.cpp test_streams.cpp
          test_lyapunov_check_program.cpp)
target_link_libraries(lyapunov_check_tests PRIVATE lyapunov_check_lib analysis_test_common nlohmann_json::nlohmann_json)
target_compile_definitions(lyapunov_check_tests PRIVATE LYAPUNOV_CHECK_BINARY="$<TARGET_FILE:lyapunov_check>"
                           PUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(lyapunov_check_tests lyapunov_check)

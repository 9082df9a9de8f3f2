# ik_verify: the numeric inverse kinematics (lib/puma560/kinematics/numeric_inverse_kinematics), the
# sweep's generators and per-pose classification on hand-made cases, and the program end to
# end (a smoke run, byte-identical output across thread counts, bad input).
puma_add_test(NAME ik_verify_tests LABELS analysis
  SOURCES test_numeric_inverse_kinematics.cpp test_ik_sweep.cpp test_ik_verify_program.cpp)
target_link_libraries(ik_verify_tests PRIVATE ik_verify_lib analysis_test_common nlohmann_json::nlohmann_json)
target_compile_definitions(ik_verify_tests PRIVATE IK_VERIFY_BINARY="$<TARGET_FILE:ik_verify>")
add_dependencies(ik_verify_tests ik_verify)

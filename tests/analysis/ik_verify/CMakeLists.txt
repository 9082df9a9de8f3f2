# ik_verify: the numeric inverse kinematics (lib/puma560/kinematics/numeric_inverse_kinematics), the
# sweep's generators and per-pose classification on hand-made cases, and the program end to
# end (a smoke run, byte-identical output across thread counts, bad input).
puma_add_analysis_test(PROGRAM ik_verify
  SOURCES test_numeric_inverse_kinematics.cpp test_ik_sweep.cpp test_ik_verify_program.cpp)

# normal_mobility: the pose study and slice on small inputs (Wilson interval against known
# values, thread-count independence), the reference sphere scenarios' mobility along their
# whole desired path against an independent constrained solve (issue 17), and a smoke run of
# the binary.
puma_add_analysis_test(PROGRAM normal_mobility
  SOURCES test_pose_mobility.cpp test_reference_spheres.cpp test_normal_mobility_program.cpp)

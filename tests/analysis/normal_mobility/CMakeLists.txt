# normal_mobility: the pose study and slice on small inputs (Wilson interval against known
# values, thread-count independence), the reference sphere scenarios' mobility along their
# whole desired path against an independent constrained solve (issue 17), and a smoke run of
# the binary.
puma_add_test(NAME normal_mobility_tests LABELS analysis
  SOURCES test_pose_mobility.cpp test_reference_spheres.cpp test_normal_mobility_program.cpp)
target_link_libraries(normal_mobility_tests PRIVATE normal_mobility_lib analysis_test_common
                      nlohmann_json::nlohmann_json)
target_compile_definitions(normal_mobility_tests PRIVATE
  PUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  NORMAL_MOBILITY_BINARY="$<TARGET_FILE:normal_mobility>")
add_dependencies(normal_mobility_tests normal_mobility)

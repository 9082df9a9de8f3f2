# The workspace analysis (analysis/workspace): its library parts on inputs with known answers
# (sampled annulus and ball, the analytic annulus of the planar wrist, the quadrature
# references, a singular configuration, the exact dexterity test against the IK), and the
# program itself (a smoke run, byte-identical output for --threads 1 and 2, exit codes).
puma_add_test(NAME workspace_tests LABELS analysis
  SOURCES test_alpha_shapes.cpp test_workspace_geometry.cpp test_workspace_program.cpp)
target_link_libraries(workspace_tests PRIVATE workspace_lib analysis_test_common nlohmann_json::nlohmann_json)
target_compile_definitions(workspace_tests PRIVATE WORKSPACE_BINARY="$<TARGET_FILE:workspace>")
add_dependencies(workspace_tests workspace)

# The workspace analysis (analysis/workspace): its library parts on inputs with known answers
# (sampled annulus and ball, the analytic annulus of the planar wrist, the quadrature
# references, a singular configuration, the exact dexterity test against the IK), and the
# program itself (a smoke run, byte-identical output for --threads 1 and 2, exit codes).
puma_add_analysis_test(PROGRAM workspace
  SOURCES test_alpha_shapes.cpp test_workspace_geometry.cpp test_workspace_program.cpp)

# singularity_map: its library parts (det J check, arrangement, grid flood fill, labels,
# non-cuspidality) on small inputs with known answers, and a smoke run of the binary.
puma_add_analysis_test(PROGRAM singularity_map
  SOURCES test_determinant.cpp test_arrangement.cpp test_aspects.cpp test_singularity_map_program.cpp)

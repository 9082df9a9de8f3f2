# singularity_map: its library parts (det J check, arrangement, grid flood fill, labels,
# non-cuspidality) on small inputs with known answers, and a smoke run of the binary.
puma_add_test(NAME singularity_map_tests LABELS analysis
  SOURCES test_determinant.cpp test_arrangement.cpp test_aspects.cpp test_singularity_map_program.cpp)
target_link_libraries(singularity_map_tests PRIVATE singularity_map_lib analysis_test_common nlohmann_json::nlohmann_json)
target_compile_definitions(singularity_map_tests PRIVATE
  SINGULARITY_MAP_BINARY="$<TARGET_FILE:singularity_map>")
add_dependencies(singularity_map_tests singularity_map)

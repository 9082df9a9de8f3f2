# thesis_claims: unit tests of its claim logic on synthetic runs (test_claims.cpp), of the
# stress variants (manifest, substitution, the two columns: test_variants.cpp) and
# end-to-end runs of the built binary on the ten scenario files (test_thesis_claims_program.cpp).
puma_add_test(NAME thesis_claims_tests LABELS analysis
  SOURCES test_claims.cpp test_variants.cpp test_thesis_claims_program.cpp)
target_link_libraries(thesis_claims_tests PRIVATE thesis_claims_lib analysis_test_common nlohmann_json::nlohmann_json)
target_compile_definitions(thesis_claims_tests PRIVATE
  THESIS_CLAIMS_BINARY="$<TARGET_FILE:thesis_claims>"
  PUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(thesis_claims_tests thesis_claims)

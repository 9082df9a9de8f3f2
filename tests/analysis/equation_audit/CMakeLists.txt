# equation_audit: the classifications that matter (a typo, a substantive error, a holding
# equation, a notation note) would fail these tests if they flipped; the committed
# proofs/errata.md must equal what the program generates; every test named as "checked by"
# exists; the program end to end (smoke run, byte-identical across --threads, bad input).
puma_add_test(NAME equation_audit_tests LABELS analysis
  SOURCES test_equation_audit.cpp test_equation_audit_program.cpp)
target_link_libraries(equation_audit_tests PRIVATE equation_audit_lib analysis_common analysis_test_common nlohmann_json::nlohmann_json)
target_compile_definitions(equation_audit_tests PRIVATE EQUATION_AUDIT_BINARY="$<TARGET_FILE:equation_audit>"
                           PUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(equation_audit_tests equation_audit)

# golden_traces: the CSV format, the tolerance derivation and the comparison on hand-made
# sets. The committed golden sets themselves are checked in tests/golden.
puma_add_test(NAME golden_traces_tests LABELS analysis SOURCES test_golden_lib.cpp)
target_link_libraries(golden_traces_tests PRIVATE golden_traces_lib)

# The plumbing of analysis/common itself (label analysis): the Markdown table builder and the
# shared parallel map (analysis/common/parallel.hpp: determinism and error policy).
puma_add_test(NAME analysis_common_tests LABELS analysis SOURCES test_markdown_table.cpp test_parallel.cpp)
target_link_libraries(analysis_common_tests PRIVATE analysis_common)

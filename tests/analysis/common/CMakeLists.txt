# The plumbing of analysis/common itself (label analysis): the Markdown table builder, the
# shared parallel map (analysis/common/parallel.hpp: determinism and error policy) and the
# option plumbing of the programs (program_options.hpp: every refusal word for word, the help
# text, the conversions).
puma_add_test(NAME analysis_common_tests LABELS analysis
  SOURCES test_markdown_table.cpp test_parallel.cpp test_program_options.cpp)
target_link_libraries(analysis_common_tests PRIVATE analysis_common)

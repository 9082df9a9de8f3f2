# analysis_test_common: runs a built analysis program (no shell) and captures its exit
# status, stdout and stderr; temporary folders; reading and writing files. Shared by the
# program tests of tests/analysis/*.
add_library(analysis_test_common STATIC run_program.cpp)
target_include_directories(analysis_test_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The shared option plumbing of the analysis programs (analysis/common/program_options.hpp):
# every refusal word for word, the help text, the conversions.
puma_add_test(NAME analysis_common_tests LABELS analysis SOURCES test_program_options.cpp)
target_link_libraries(analysis_common_tests PRIVATE analysis_common)

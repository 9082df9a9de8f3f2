# analysis_test_common: runs a built analysis program (no shell) and captures its exit
# status, stdout and stderr; temporary folders; reading and writing files. Shared by the
# program tests of tests/analysis/*.
add_library(analysis_test_common STATIC run_program.cpp)
target_include_directories(analysis_test_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

# The shared parallel map (analysis/common/parallel.hpp): determinism and error policy.
puma_add_test(NAME analysis_common_tests LABELS unit SOURCES test_parallel.cpp)
target_link_libraries(analysis_common_tests PRIVATE analysis_common)

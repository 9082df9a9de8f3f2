# Test suite: unit tests, RapidCheck properties, golden/oracle comparisons (KDL), CLI tests.
find_package(GTest REQUIRED)
find_package(rapidcheck REQUIRED)
find_package(orocos_kdl REQUIRED)
include(GoogleTest)

# Shared test helpers (random states, the KDL oracle chain).
add_library(puma_test_support STATIC
  support/random_states.cpp
  support/kdl_chain.cpp)
target_include_directories(puma_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(puma_test_support PUBLIC puma560 ${orocos_kdl_LIBRARIES})
target_include_directories(puma_test_support SYSTEM PUBLIC ${orocos_kdl_INCLUDE_DIRS})

# The child-process runner (support/run_program.hpp): runs a built program like a user and
# captures its exit status, stdout and stderr; temporary folders. It links nothing of the
# library, so the CLI, analysis and bad-input tests see the programs from the outside.
add_library(puma_test_process STATIC support/run_program.cpp)
target_include_directories(puma_test_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(puma_test_process PUBLIC GTest::gtest)

# puma_add_test(NAME name SOURCES ... LABELS ... [RC_PARAMS "..."]): one gtest binary,
# every TEST a ctest; RC_PARAMS is passed to RapidCheck properties.
function(puma_add_test)
  cmake_parse_arguments(T "" "NAME;RC_PARAMS" "SOURCES;LABELS" ${ARGN})
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE puma_test_support rapidcheck rapidcheck_gtest
                        GTest::gtest GTest::gtest_main)
  # Eigen and gtest dominate compile time: precompile them once per test binary.
  target_precompile_headers(${T_NAME} PRIVATE <gtest/gtest.h> <Eigen/Core> <Eigen/Geometry>
                            <Eigen/Cholesky> <Eigen/Eigenvalues>)
  gtest_discover_tests(${T_NAME} DISCOVERY_TIMEOUT 60
    PROPERTIES LABELS "${T_LABELS}" ENVIRONMENT "RC_PARAMS=${T_RC_PARAMS}")
endfunction()

# Formatting: every C++ file as .clang-format says (clang-format 14); tools/check-format --fix
# reformats.
add_test(NAME format.check COMMAND ${PROJECT_SOURCE_DIR}/tools/check-format)
set_tests_properties(format.check PROPERTIES LABELS "lint" TIMEOUT 300)
# No function over 150 lines (issue 20): .clang-tidy's readability-function-size must flag a
# 151-line function and not a 150-line one (well under a second). The whole tree is checked by
# tools/check-function-size (about 10 min, not in the default suite) and tools/run-clang-tidy.
add_test(NAME lint.function_size_self_test
         COMMAND ${PROJECT_SOURCE_DIR}/tools/check-function-size --self-test)
set_tests_properties(lint.function_size_self_test PROPERTIES LABELS "lint" TIMEOUT 60)
# Static analysis: every translation unit through clang-tidy (.clang-tidy). About 25 min on 2
# cores, so not in the default suite: -DPUMA_CLANG_TIDY_TEST=ON adds it (label lint-slow), or
# run tools/run-clang-tidy directly.
option(PUMA_CLANG_TIDY_TEST "Add the ctest lint.clang_tidy (clang-tidy over every file)" OFF)
if(PUMA_CLANG_TIDY_TEST)
  add_test(NAME lint.clang_tidy COMMAND ${PROJECT_SOURCE_DIR}/tools/run-clang-tidy)
  set_tests_properties(lint.clang_tidy PROPERTIES LABELS "lint-slow" TIMEOUT 7200)
endif()

add_subdirectory(unit)
add_subdirectory(allocation)
add_subdirectory(property)
add_subdirectory(golden)
add_subdirectory(cli)
add_subdirectory(analysis)
add_subdirectory(fuzz)

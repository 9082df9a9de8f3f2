# Test time limits under the sanitizers.
#
# A few tests carry their own time limit (the golden traces, the CLI end-to-end runs, the
# package test, the fuzz corpus replays), sized for the Release build with about a factor of
# two to spare. Under AddressSanitizer + UndefinedBehaviorSanitizer (preset asan, -O1) the
# same tests run 3-10 times slower: measured on 2 cores (2026-12-12), a golden trace took
# 120-165 s against its 300 s and cli.report_html 443 s against its 900 s. Every explicit
# limit is therefore multiplied by PUMA_TEST_TIMEOUT_FACTOR, 4 when CMAKE_CXX_FLAGS hold
# -fsanitize= and 1 otherwise, so that a sanitizer run on a slower machine fails on a real
# hang and not on the margin. The tests gtest discovers at build time have no limit of their
# own: the test presets' execution.timeout (CMakePresets.json) limits them.

if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=")
  set(_puma_default_timeout_factor 4)
else()
  set(_puma_default_timeout_factor 1)
endif()
set(PUMA_TEST_TIMEOUT_FACTOR ${_puma_default_timeout_factor} CACHE STRING
    "Multiplier for the tests' explicit time limits (4 under -fsanitize=, else 1)")
if(NOT PUMA_TEST_TIMEOUT_FACTOR MATCHES "^[1-9][0-9]*$")
  message(FATAL_ERROR "PUMA_TEST_TIMEOUT_FACTOR must be a positive integer, "
                      "got '${PUMA_TEST_TIMEOUT_FACTOR}'")
endif()

# puma_test_timeout(TEST SECONDS): the test's time limit, SECONDS in the Release build, times
# PUMA_TEST_TIMEOUT_FACTOR. Call it in the directory that added the test.
function(puma_test_timeout test seconds)
  math(EXPR scaled "${seconds} * ${PUMA_TEST_TIMEOUT_FACTOR}")
  set_tests_properties(${test} PROPERTIES TIMEOUT ${scaled})
endfunction()

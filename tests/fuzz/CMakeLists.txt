# Fuzz targets for every parser of outside input (tests/fuzz/README.md):
#   model            lib/puma560/model parse_model (+ kinematic_parameters)
#   scenario         lib/puma560/scenario parse_scenario (+ the scenario_to_json round trip)
#   cli_args         tools/cli parse_numbers / parse_finite / parse_integer and whole fk, ik,
#                    jac, dyn invocations (joint vectors, --pose, --tool)
#   golden_csv       analysis/golden_traces parse_csv (+ the to_csv round trip)
#   golden_manifest  analysis/golden_traces parse_manifest
#   check_dh         lib/puma560/model_check data_entries and check_dh
# Every build (any compiler) replays each corpus tests/fuzz/corpus/<target> in the default
# suite: ctest fuzz_replay.<target>, labels unit and fuzz-replay. With
# -DPUMA_BUILD_FUZZERS=ON and clang, the libFuzzer binaries <target>_fuzzer are built too,
# with the parsers' libraries instrumented (-fsanitize=fuzzer-no-link,address,undefined).
option(PUMA_BUILD_FUZZERS "Build the libFuzzer targets of tests/fuzz (clang only)" OFF)

set(PUMA_FUZZ_TARGETS model scenario cli_args golden_csv golden_manifest check_dh)

set(_fuzz_libs_model puma560)
set(_fuzz_libs_scenario puma560)
set(_fuzz_libs_cli_args puma_cli)  # tools/cli: everything of `puma` but main()
set(_fuzz_libs_golden_csv golden_traces_lib)
set(_fuzz_libs_golden_manifest golden_traces_lib)
set(_fuzz_libs_check_dh puma560)

if(PUMA_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "PUMA_BUILD_FUZZERS needs clang (libFuzzer): configure with CMAKE_CXX_COMPILER=clang++")
  endif()
  set(_sanitizers address,undefined)
  set(_sanitize_flags -fno-omit-frame-pointer -fno-sanitize-recover=undefined -g)
  # Coverage instrumentation and sanitizers in the code under test, not only in the targets.
  foreach(lib puma560 golden_traces_lib puma_cli)
    target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,${_sanitizers} ${_sanitize_flags})
    target_link_options(${lib} INTERFACE -fsanitize=${_sanitizers})
  endforeach()
endif()

foreach(t ${PUMA_FUZZ_TARGETS})
  # Corpus replay (no libFuzzer): replay_main.cpp calls the target on every corpus file.
  add_executable(fuzz_replay_${t} ${t}_fuzzer.cpp replay_main.cpp)
  target_include_directories(fuzz_replay_${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(fuzz_replay_${t} PRIVATE ${_fuzz_libs_${t}})
  add_test(NAME fuzz_replay.${t} COMMAND fuzz_replay_${t} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t})
  set_tests_properties(fuzz_replay.${t} PROPERTIES LABELS "unit;fuzz-replay")
  puma_test_timeout(fuzz_replay.${t} 120)

  if(PUMA_BUILD_FUZZERS)
    add_executable(${t}_fuzzer ${t}_fuzzer.cpp)
    target_include_directories(${t}_fuzzer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(${t}_fuzzer PRIVATE ${_fuzz_libs_${t}})
    target_compile_options(${t}_fuzzer PRIVATE -fsanitize=fuzzer,${_sanitizers} ${_sanitize_flags})
    target_link_options(${t}_fuzzer PRIVATE -fsanitize=fuzzer,${_sanitizers})
  endif()
endforeach()

# The driver itself: an exception escaping a target must fail the replay.
add_executable(fuzz_replay_escape escape_target.cpp replay_main.cpp)
target_include_directories(fuzz_replay_escape PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME fuzz_replay.detects_escape
         COMMAND fuzz_replay_escape ${CMAKE_CURRENT_SOURCE_DIR}/escape_input)
set_tests_properties(fuzz_replay.detects_escape PROPERTIES LABELS "unit;fuzz-replay" WILL_FAIL TRUE)

# Every replay binary, for builds that pick their targets (tools/run-tests' sanitizer pass
# runs the unit label, which includes these tests).
set(_fuzz_replay_binaries fuzz_replay_escape)
foreach(t ${PUMA_FUZZ_TARGETS})
  list(APPEND _fuzz_replay_binaries fuzz_replay_${t})
endforeach()
add_custom_target(fuzz_replay DEPENDS ${_fuzz_replay_binaries})

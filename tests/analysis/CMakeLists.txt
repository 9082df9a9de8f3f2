# Tests of the analysis programs (label "analysis"), one folder a program as in analysis/.

# puma_add_analysis_test(PROGRAM name SOURCES ... [LIBS ...] [DEFINITIONS ...]): the tests
# of analysis/<name>, a gtest binary <name>_tests linking <name>_lib and the child-process
# runner (tests/support/run_program.hpp), with <NAME>_BINARY the built program and
# PUMA_SOURCE_DIR the source tree; the program is built before its tests.
function(puma_add_analysis_test)
  cmake_parse_arguments(T "" "PROGRAM" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  set(tests ${T_PROGRAM}_tests)
  puma_add_test(NAME ${tests} LABELS analysis SOURCES ${T_SOURCES})
  target_link_libraries(${tests} PRIVATE ${T_PROGRAM}_lib ${T_LIBS} puma_test_process
                        nlohmann_json::nlohmann_json)
  string(TOUPPER ${T_PROGRAM} program_upper)
  target_compile_definitions(${tests} PRIVATE
    ${program_upper}_BINARY="$<TARGET_FILE:${T_PROGRAM}>"
    PUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}" ${T_DEFINITIONS})
  add_dependencies(${tests} ${T_PROGRAM})
endfunction()

# Every program of analysis/ that has a test folder here.
get_property(analysis_dirs DIRECTORY ${PROJECT_SOURCE_DIR}/analysis PROPERTY SUBDIRECTORIES)
foreach(dir IN LISTS analysis_dirs)
  get_filename_component(program ${dir} NAME)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${program}/CMakeLists.txt)
    add_subdirectory(${program})
  endif()
endforeach()

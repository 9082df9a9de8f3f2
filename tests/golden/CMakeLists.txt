# Golden tests: our kinematics and dynamics against an independent oracle (Orocos KDL chains
# built from the model data, tests/support/kdl_chain.hpp) and against values derived by hand
# from Table 1.1. No expected number here comes from our own code.
# Every tests/golden/test_*.cpp is part of the golden-test binary.
file(GLOB GOLDEN_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
puma_add_test(NAME golden_tests LABELS golden SOURCES ${GOLDEN_TEST_SOURCES})

# The committed golden sets (tests/golden/traces, tools/regen-golden): their provenance, the
# KDL cross-checks of what they store, and the sensitivity of the comparison.
target_link_libraries(golden_tests PRIVATE golden_traces_lib)
target_compile_definitions(golden_tests PRIVATE PUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A fresh run of every golden set against its file: one ctest per set.
file(GLOB PUMA_GOLDEN_SCENARIOS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/*.json)
set(PUMA_GOLDEN_SETS ik_reference dynamics_reference)
foreach(f ${PUMA_GOLDEN_SCENARIOS})
  get_filename_component(n ${f} NAME_WE)
  list(APPEND PUMA_GOLDEN_SETS ${n})
endforeach()
foreach(n ${PUMA_GOLDEN_SETS})
  add_test(NAME golden.trace.${n}
           COMMAND $<TARGET_FILE:golden_traces> compare --only ${n} --threads 1 --quiet)
  set_tests_properties(golden.trace.${n} PROPERTIES LABELS golden)
  puma_test_timeout(golden.trace.${n} 300)
endforeach()

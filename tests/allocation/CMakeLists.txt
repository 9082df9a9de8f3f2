# Allocation tests (issue 19): the control steps, state rates and plant rates allocate
# nothing after construction. A separate binary, because it replaces the global operator new
# (counting_new.cpp); every tests/allocation/test_*.cpp is part of it. Label "allocation":
# the Release suite runs it, the sanitizer run does not (ASan has its own operator new).
file(GLOB ALLOCATION_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
puma_add_test(NAME allocation_tests LABELS allocation
              SOURCES counting_new.cpp ${ALLOCATION_TEST_SOURCES}
                      ${PROJECT_SOURCE_DIR}/tests/support/control_laws.cpp)
target_compile_definitions(allocation_tests PRIVATE PUMA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

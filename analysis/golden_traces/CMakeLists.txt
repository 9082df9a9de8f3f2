# golden_traces: the golden reference sets of tests/golden/traces (record, assemble with
# tolerances from measured spread, compare). The library part is golden_traces_lib so the
# tests (tests/analysis/golden_traces) can call it.
find_package(Threads REQUIRED)

add_library(golden_traces_lib STATIC golden_set.cpp golden_runs.cpp golden_tolerance.cpp golden_compare.cpp)
target_include_directories(golden_traces_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(golden_traces_lib PUBLIC puma560 PRIVATE nlohmann_json::nlohmann_json)

string(TOUPPER "${CMAKE_BUILD_TYPE}" _golden_config)
add_executable(golden_traces main.cpp)
target_link_libraries(golden_traces PRIVATE golden_traces_lib analysis_common puma560 Threads::Threads
                      nlohmann_json::nlohmann_json)
target_compile_definitions(golden_traces PRIVATE
  PUMA_CXX_FLAGS="${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_golden_config}}")

# ik_verify: the analytic inverse kinematics against the generating configuration, the DH
# product and the independent numeric solver. The sweep and its rendering are a small library
# (ik_verify_lib) so the tests (tests/analysis/ik_verify) can call them; main.cpp parses the
# options, runs, prints and writes.
find_package(Threads REQUIRED)

add_library(ik_verify_lib STATIC ik_sweep.cpp ik_report.cpp)
target_include_directories(ik_verify_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ik_verify_lib PUBLIC puma560 Threads::Threads PRIVATE analysis_common nlohmann_json::nlohmann_json)

add_executable(ik_verify main.cpp)
target_link_libraries(ik_verify PRIVATE ik_verify_lib analysis_common puma560)

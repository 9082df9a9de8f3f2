# thesis_claims: runs the ten Ch. 3 experiments (the reference runs) and the stress variants
# and evaluates the thesis' claims on them, one column each.
# The claim logic (facts from a run, verdicts, rendering) is a small library of its own so
# the tests (tests/analysis) can check it on synthetic runs; main.cpp parses options, runs
# the experiments in parallel and writes the files.
find_package(Threads REQUIRED)

add_library(thesis_claims_lib STATIC claims.cpp claims_report.cpp variants_manifest.cpp variant_claims.cpp)
target_include_directories(thesis_claims_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(thesis_claims_lib PUBLIC puma560 PRIVATE analysis_common nlohmann_json::nlohmann_json)

add_executable(thesis_claims main.cpp)
target_link_libraries(thesis_claims PRIVATE thesis_claims_lib analysis_common puma560 nlohmann_json::nlohmann_json Threads::Threads)

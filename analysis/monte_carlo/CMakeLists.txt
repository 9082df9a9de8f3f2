# monte_carlo: the Monte Carlo robustness study of issue 19 (random model errors per reference
# experiment, the distributions of the thesis' metrics, shards and their merge). The draws,
# the raw-result files, the quantiles, the certified-bound check and the outputs are a small
# library (monte_carlo_lib) the tests call; main.cpp parses the options, runs, writes.
# It reuses control_comparison's trace metrics and worst_case's residuals and states.
find_package(Threads REQUIRED)

add_library(monte_carlo_lib STATIC draws.cpp quantiles.cpp shards.cpp certified_check.cpp
            report.cpp)
target_include_directories(monte_carlo_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(monte_carlo_lib PUBLIC puma560 analysis_common PRIVATE control_comparison_lib
                      worst_case_lib nlohmann_json::nlohmann_json)

add_executable(monte_carlo main.cpp)
target_link_libraries(monte_carlo PRIVATE monte_carlo_lib analysis_common puma560
                      Threads::Threads)

# lyapunov_check: does the passivity argument of the Passive/PID law hold numerically?
# Skew-symmetry of A_dot - 2C, V = 1/2 r^T A r along the simulated passive runs against its
# predicted derivative and the ultimate bound under model error, and the constants of the
# proof certified by interval arithmetic (Boost.Interval) over the joint-limit box. The checks
# are a small library (lyapunov_check_lib) the tests call; main.cpp parses, runs, writes.
find_package(Threads REQUIRED)
find_package(Boost REQUIRED)

add_library(lyapunov_check_lib STATIC
  certified_bounds.cpp interval_matrix.cpp skew_check.cpp slotine_li.cpp passive_runs.cpp lyapunov_check.cpp report.cpp)
target_include_directories(lyapunov_check_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(lyapunov_check_lib PUBLIC puma560 Boost::headers Threads::Threads
                      PRIVATE analysis_common nlohmann_json::nlohmann_json)
# The interval arithmetic rounds to nearest and widens each result by one ulp (interval.hpp):
# no a*b+c may be contracted into an FMA before the widening.
target_compile_options(lyapunov_check_lib PUBLIC -ffp-contract=off)

add_executable(lyapunov_check main.cpp)
target_link_libraries(lyapunov_check PRIVATE lyapunov_check_lib analysis_common puma560)

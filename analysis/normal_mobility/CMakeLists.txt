# normal_mobility: the force-loop mobility of the Euclidean (S J_c)^+ DNL law over the
# workspace (random in-limit poses and a (theta2, theta3) slice) and the deterministic search
# for the reference sphere placement (--place-sphere; issue 17). The computations are a small
# library (normal_mobility_lib) so tests/analysis/normal_mobility can call them; main.cpp
# parses options and writes the files.
add_library(normal_mobility_lib STATIC pose_mobility.cpp sphere_placement.cpp report.cpp)
target_include_directories(normal_mobility_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(normal_mobility_lib PUBLIC puma560 analysis_common
                      PRIVATE nlohmann_json::nlohmann_json)

add_executable(normal_mobility main.cpp)
target_link_libraries(normal_mobility PRIVATE normal_mobility_lib analysis_common puma560)

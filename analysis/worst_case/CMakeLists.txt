# worst_case: how wrong can the controller's model be before the thesis' gains stop being
# enough (issue: worst-case model-error search). The residuals, the searches (NLopt), the
# Ipopt confirmation, the trajectory states and the simulation cross-check are a small library
# (worst_case_lib) the tests call; main.cpp parses the options, runs, prints and writes.
find_package(Threads REQUIRED)
find_package(NLopt REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET ipopt)

add_library(worst_case_lib STATIC residual.cpp states.cpp search.cpp ipopt_confirm.cpp cross_check.cpp study.cpp report.cpp)
target_include_directories(worst_case_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(worst_case_lib PUBLIC puma560 Threads::Threads PRIVATE analysis_common NLopt::nlopt PkgConfig::IPOPT nlohmann_json::nlohmann_json)

add_executable(worst_case main.cpp)
target_link_libraries(worst_case PRIVATE worst_case_lib analysis_common puma560)

# cli11_rules: the conventions both command lines hold CLI11 to, where `puma` (tools/cli) and
# the analysis programs (analysis/common/program_options) parse the same way. Internal: linked
# by puma_cli and analysis_common, not part of the installed puma560 package.
find_package(CLI11 CONFIG REQUIRED)
add_library(cli11_rules STATIC cli11_rules.cpp)
target_include_directories(cli11_rules PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cli11_rules PUBLIC CLI11::CLI11)

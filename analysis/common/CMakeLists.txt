# analysis_common: the plumbing the analysis programs share (their options on CLI11, with the
# validators that word a refused value and the mapping of CLI11's errors to the README's
# messages, the 0/2/3 exit-status convention, the output folder and file writing, the seeded
# parallel sampling loop, the Markdown table of the .md outputs), so each main.cpp keeps only
# its own options and its run. CLI11 (Debian libcli11-dev, header-only) is public:
# program_options.hpp hands out CLI::App.
find_package(Threads REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
add_library(analysis_common STATIC program_options.cpp output.cpp parallel.cpp
            path_component.cpp markdown_table.cpp)
target_include_directories(analysis_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# {fmt} for the programs' text layouts (aligned columns); the shared number formats are
# lib/puma560/output/number_format.hpp.
target_link_libraries(analysis_common PUBLIC puma560 Threads::Threads fmt::fmt CLI11::CLI11
                      PRIVATE cli11_rules)

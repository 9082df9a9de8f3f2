# The `puma` command-line tool: one file per subcommand over the puma560 library, the option
# layer over CLI11 they declare their options with (options, typed_options, common_options),
# the --help formatter, the command line that dispatches to them, and the output formatting.
# Everything but main() is the library puma_cli, which the CLI unit tests and the cli_args
# fuzz target link.
find_package(CLI11 CONFIG REQUIRED)

add_library(puma_cli STATIC
  command_line.cpp
  options.cpp
  typed_options.cpp
  help_format.cpp
  common_options.cpp
  json_output.cpp
  text_output.cpp
  fk.cpp
  ik.cpp
  jac.cpp
  dyn.cpp
  verify.cpp
  verification.cpp
  verification_support.cpp
  verification_dynamics.cpp
  verification_report.cpp
  report.cpp
  child_process.cpp
  sim.cpp
  check_dh.cpp
  markdown_html.cpp
  report_steps.cpp
  report_document.cpp)
target_include_directories(puma_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(puma_cli PUBLIC puma560 CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)

add_executable(puma main.cpp)
target_link_libraries(puma PRIVATE puma_cli)

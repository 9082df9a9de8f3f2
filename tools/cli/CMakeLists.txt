# The `puma` command-line tool: one file per subcommand over the puma560 library, the option
# layer over CLI11 they declare their options with (options, typed_options, common_options),
# the --help formatter, the command line that dispatches to them, and the output formatting.
# Everything but main() is the library puma_cli, which the CLI unit tests and the cli_args
# fuzz target link.
find_package(CLI11 CONFIG REQUIRED)
add_subdirectory(cli11_rules)  # the CLI11 conventions puma_cli and analysis_common share

# The report page (`puma report`): its documents, the Markdown -> HTML of cmark-gfm and the
# page template reports/page_template.html embedded at build time, as a static library that
# puma_cli and the page's unit tests (tests/cli/report_page_tests) link. Debian's cmark-gfm
# ships no CMake config and a pkg-config file for the core library only.
find_path(CMARK_GFM_INCLUDE_DIR cmark-gfm-core-extensions.h REQUIRED)
find_library(CMARK_GFM_LIBRARY cmark-gfm REQUIRED)
find_library(CMARK_GFM_EXTENSIONS_LIBRARY cmark-gfm-extensions REQUIRED)
set(PUMA_REPORT_PAGE_TEMPLATE_FILE ${PROJECT_SOURCE_DIR}/reports/page_template.html)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PUMA_REPORT_PAGE_TEMPLATE_FILE})
file(READ ${PUMA_REPORT_PAGE_TEMPLATE_FILE} PUMA_REPORT_PAGE_TEMPLATE)
configure_file(report_page_template_text.cpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/report_page_template_text.cpp @ONLY)
add_library(puma_report_page STATIC
  markdown_html.cpp
  report_page_template.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/report_page_template_text.cpp
  report_findings.cpp
  report_page_parts.cpp
  report_page_steps.cpp
  report_page_worst_case.cpp
  report_page_stability.cpp
  report_page.cpp
  report_steps.cpp
  report_document.cpp)
target_include_directories(puma_report_page PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}
                           PRIVATE ${CMARK_GFM_INCLUDE_DIR})
# The report steps are designated initializers that name the fields they set and leave the
# others to their default member initializers; GCC's -Wextra would flag every omitted field.
target_compile_options(puma_report_page PRIVATE -Wno-missing-field-initializers)
target_link_libraries(puma_report_page
  PUBLIC puma560 nlohmann_json::nlohmann_json
  PRIVATE ${CMARK_GFM_EXTENSIONS_LIBRARY} ${CMARK_GFM_LIBRARY})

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
  check_dh.cpp)
target_include_directories(puma_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(puma_cli PUBLIC puma560 CLI11::CLI11
                      PRIVATE cli11_rules puma_report_page nlohmann_json::nlohmann_json)

add_executable(puma main.cpp)
target_link_libraries(puma PRIVATE puma_cli)

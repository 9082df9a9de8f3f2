# CLI contract tests: a gtest program that runs the built `puma` binary with arguments and
# checks its exit code, its stdout (parsed as JSON where JSON is promised) and its stderr.
# It deliberately does not link the library: the binary is tested as a user sees it, through
# tests/support/run_program.
add_executable(cli_tests
  run_puma.cpp
  test_args.cpp
  test_check_dh.cpp
  test_dyn.cpp
  test_fk.cpp
  test_help.cpp
  test_ik.cpp
  test_jac.cpp
  test_model_file.cpp
  test_sim.cpp
  test_text_output.cpp
  test_verify.cpp)
target_include_directories(cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(cli_tests PRIVATE puma_test_process GTest::gtest GTest::gtest_main
                      nlohmann_json::nlohmann_json Eigen3::Eigen)
target_compile_definitions(cli_tests PRIVATE
  PUMA_BINARY="$<TARGET_FILE:puma>"
  PUMA_MODEL_FILE="${CMAKE_CURRENT_SOURCE_DIR}/../../lib/puma560/model/puma560_akb.json"
  PUMA_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/../../scenarios"
  PUMA_EXPECTED_VERSION="${PROJECT_VERSION}"
  PUMA_EXPECTED_COMMIT="${PUMA_GIT_COMMIT}")
add_dependencies(cli_tests puma)
gtest_discover_tests(cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

# The option layer of `puma` over CLI11 (tools/cli/options.hpp, typed_options.hpp,
# help_format.hpp), linked directly: the rules no command line of the binary isolates.
add_executable(cli_option_tests test_command_options.cpp)
target_link_libraries(cli_option_tests PRIVATE puma_cli GTest::gtest GTest::gtest_main)
gtest_discover_tests(cli_option_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)

# tools/plot-experiment (the thesis' experiment figures, gnuplot): short planar and 3-D runs
# of the built `puma sim`, every panel as SVG and PNG, and the refusals of a bad trace.
add_test(NAME cli.plot_experiment
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/plot_experiment_test.sh
                 $<TARGET_FILE:puma> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.plot_experiment PROPERTIES LABELS cli)
puma_test_timeout(cli.plot_experiment 180)

# The main job (`puma report --quick`, every step with tiny sample counts) and its HTML page
# in headless Chromium.
add_test(NAME cli.report_html COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/report_html_test.sh $<TARGET_FILE:puma>)
set_tests_properties(cli.report_html PROPERTIES LABELS cli)
puma_test_timeout(cli.report_html 900)

# Determinism (issue 9): verify, check-dh, sim, report --quick (--threads 1 vs 2) and
# golden_traces record give byte-identical JSON/CSV/Markdown across runs and thread counts.
add_test(NAME cli.determinism
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/determinism_test.sh
                 $<TARGET_FILE:puma> ${PROJECT_SOURCE_DIR})
set_tests_properties(cli.determinism PROPERTIES LABELS "cli;determinism")
puma_test_timeout(cli.determinism 300)

# The report page's pieces (tools/cli: the cmark-gfm Markdown conversion, the page template,
# the findings panel from claims.json), unit-tested on their own.
add_executable(report_page_tests test_report_markdown.cpp test_report_page.cpp)
target_link_libraries(report_page_tests PRIVATE puma_report_page GTest::gtest GTest::gtest_main)
# NO_PRETTY_VALUES: the parameterised Markdown cases are named by their claim (a name
# generator), which the default pretty-value rewrite would follow with their bytes.
gtest_discover_tests(report_page_tests NO_PRETTY_VALUES PROPERTIES LABELS "cli;unit"
                     DISCOVERY_TIMEOUT 60)

# The `puma` command-line tool: one file per subcommand over the puma560 library, plus the
# shared argument parsing and output formatting.
add_executable(puma
  main.cpp
  args.cpp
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
target_link_libraries(puma PRIVATE puma560 nlohmann_json::nlohmann_json)

# equation_audit: every numbered equation of thesis chapters 1, 3 and Annex D as printed,
# compared at random states with the verified library and classified; generates
# proofs/errata.md. The entries, the runner and the renderings are a small library
# (equation_audit_lib) so the tests (tests/analysis/equation_audit) can call them.
find_package(Threads REQUIRED)

add_library(equation_audit_lib STATIC audit_math.cpp audit_run.cpp audit_report.cpp
            entries_chapter1.cpp entries_chapter3.cpp entries_annex_d.cpp)
target_include_directories(equation_audit_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(equation_audit_lib PUBLIC puma560 Threads::Threads PRIVATE analysis_common nlohmann_json::nlohmann_json)

add_executable(equation_audit main.cpp)
target_link_libraries(equation_audit PRIVATE equation_audit_lib analysis_common puma560)

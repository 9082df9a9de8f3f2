# Analysis programs: one folder each, a thin main over library functions, writing
# machine-readable results (JSON/CSV) and a Markdown table for the reports.
add_subdirectory(common)
add_subdirectory(thesis_claims)
add_subdirectory(singularity_map)
add_subdirectory(workspace)
add_subdirectory(ik_verify)
add_subdirectory(worst_case)
add_subdirectory(equation_audit)
add_subdirectory(lyapunov_check)
add_subdirectory(gain_margins)
add_subdirectory(golden_traces)
add_subdirectory(control_comparison)
add_subdirectory(normal_mobility)

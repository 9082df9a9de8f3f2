# Tests of the analysis programs (label "analysis"), one folder a program as in analysis/.
add_subdirectory(common)
add_subdirectory(thesis_claims)
add_subdirectory(singularity_map)
add_subdirectory(workspace)
add_subdirectory(ik_verify)

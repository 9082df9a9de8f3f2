# The Python examples, run headless (matplotlib Agg) as tests (label python), so that they cannot
# rot: the force loop's stability boundary over (K_f, k_e) from batched simulations, the eight IK
# solutions of a pose as stick figures, and the notebook version of the first (nbclient).
set(PUMA_EXAMPLES_ENVIRONMENT
    "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
add_test(NAME examples.force_stability_boundary
         COMMAND ${PUMA_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/force_stability_boundary.py
                 --out ${CMAKE_CURRENT_BINARY_DIR}/force_stability_boundary.png)
add_test(NAME examples.ik_stick_figures
         COMMAND ${PUMA_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/ik_stick_figures.py
                 --out ${CMAKE_CURRENT_BINARY_DIR}/ik_stick_figures.png)
add_test(NAME examples.notebook_force_stability_boundary
         COMMAND ${PUMA_PYTHON_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/run_notebook.py
                 ${CMAKE_CURRENT_SOURCE_DIR}/force_stability_boundary.ipynb)
foreach(t examples.force_stability_boundary examples.ik_stick_figures
          examples.notebook_force_stability_boundary)
  set_tests_properties(${t} PROPERTIES LABELS python ENVIRONMENT "${PUMA_EXAMPLES_ENVIRONMENT}")
  puma_test_timeout(${t} 120)
endforeach()

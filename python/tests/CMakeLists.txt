# The pytest suite of the Python module (label python, in the default suite): every function
# against an independent oracle (PyKDL for FK, the Jacobian and the dynamics, the `puma` CLI's
# JSON for IK and the simulation), bad input, the GIL. Runs on the build tree's package.
# Files are named explicitly, so pytest cannot silently collect nothing (its exit 5).
set(PUMA_PYTEST_FILES test_kinematics.py test_ik.py test_dynamics.py test_scenario.py
    test_bad_input.py test_gil.py test_stub.py test_review_fixes.py)
list(TRANSFORM PUMA_PYTEST_FILES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
add_test(NAME python.pytest
         COMMAND ${PUMA_PYTHON_EXECUTABLE} -m pytest -q -p no:cacheprovider
                 --rootdir ${CMAKE_CURRENT_SOURCE_DIR} ${PUMA_PYTEST_FILES}
         WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(python.pytest PROPERTIES LABELS python
                     ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;PUMA_CLI=$<TARGET_FILE:puma>")
puma_test_timeout(python.pytest 120)

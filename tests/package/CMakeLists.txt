# The installed package (cmake/puma560Install.cmake) as a downstream project uses it:
# install this build into a temporary prefix, check the installed files and `puma --version`,
# and build and run tests/package/downstream with find_package(puma560) against that prefix.
# Needs the whole build (it installs every program): runs in the default suite after a build.
add_test(NAME package.install_and_downstream
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/downstream_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${PROJECT_VERSION} ${PUMA_GIT_COMMIT}
                 "${CMAKE_GENERATOR}" ${CMAKE_CXX_COMPILER} "${CMAKE_CXX_FLAGS}"
                 "${CMAKE_EXE_LINKER_FLAGS}" ${PUMA_INSTALLED_PROGRAMS})
set_tests_properties(package.install_and_downstream PROPERTIES LABELS package)
if(PUMA_BUILD_PYTHON)  # and the installed Python package (python/)
  set_tests_properties(package.install_and_downstream PROPERTIES
                       ENVIRONMENT "PUMA_PYTHON=${PUMA_PYTHON_EXECUTABLE}")
endif()
puma_test_timeout(package.install_and_downstream 300)

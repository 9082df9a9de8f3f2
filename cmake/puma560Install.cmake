# `cmake --install`: the library, its headers and an exported CMake package, the model data
# file, the `puma` command and every analysis program, and the data the programs read.
#
#   <prefix>/lib/libpuma560.a
#   <prefix>/lib/cmake/puma560/   puma560Config.cmake, puma560ConfigVersion.cmake,
#                                 puma560Targets*.cmake (imported target puma560::puma560)
#   <prefix>/include/puma560/<topic>/*.hpp   the layout the code includes:
#                                 #include "puma560/kinematics/forward_kinematics.hpp"
#   <prefix>/bin/                 puma, the analysis programs, puma-plot-experiment
#   <prefix>/share/puma560/       puma560_akb.json (the model data file) and a data tree laid
#                                 out like the source tree, so that it is a valid --source:
#                                 scenarios/, tests/golden/traces/, tools/plot-experiment,
#                                 lib/puma560/model/puma560_akb.json (a link, the plot script's default)
#
# The programs that read scenarios or golden sets default to their data folder
# (lib/puma560/model/data_directory.hpp): an installed program in <prefix>/bin uses
# <prefix>/share/puma560, a build-tree program the source tree it was built from; --source /
# --scenarios override (README.md, "Install and use as a library").
# Components: development (library, headers, package), data (share/puma560), runtime (bin/,
# docs); `cmake --install build` installs all three.
# Included from the top-level CMakeLists.txt after lib/, tools/cli and analysis/.

include(CMakePackageConfigHelpers)

set(PUMA_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/puma560)
set(PUMA_INSTALL_DATADIR ${CMAKE_INSTALL_DATADIR}/puma560)

# --- the library and its headers ------------------------------------------------------------
install(TARGETS puma560 EXPORT puma560Targets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT development)
# lib/puma560/io is internal (the JSON reader of model.cpp and scenario.cpp; it includes nlohmann/json,
# a private dependency), and so is lib/puma560/internal (the plumbing the library's .cpp files, the
# programs and the tests share: the splitmix64 generator, the require() precondition check): no
# installed header includes them.
install(DIRECTORY ${PROJECT_SOURCE_DIR}/lib/puma560/ DESTINATION ${PUMA_INSTALL_INCLUDEDIR}
        COMPONENT development FILES_MATCHING PATTERN "*.hpp"
        PATTERN "io" EXCLUDE PATTERN "internal" EXCLUDE)

# --- the CMake package -----------------------------------------------------------------------
install(EXPORT puma560Targets NAMESPACE puma560:: DESTINATION ${PUMA_INSTALL_CMAKEDIR}
        COMPONENT development)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/puma560Config.cmake.in
                              ${PROJECT_BINARY_DIR}/cmake/puma560Config.cmake
                              INSTALL_DESTINATION ${PUMA_INSTALL_CMAKEDIR}
                              PATH_VARS PUMA_INSTALL_DATADIR)
# 0.x: a minor version may change the API, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/cmake/puma560ConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/cmake/puma560Config.cmake
              ${PROJECT_BINARY_DIR}/cmake/puma560ConfigVersion.cmake
        DESTINATION ${PUMA_INSTALL_CMAKEDIR} COMPONENT development)

# --- the programs ----------------------------------------------------------------------------
# Every executable defined under analysis/ (one folder a program), found from the build system
# so that a new program is installed without a new line here.
set(PUMA_INSTALLED_PROGRAMS puma)
get_property(puma_analysis_dirs DIRECTORY ${PROJECT_SOURCE_DIR}/analysis PROPERTY SUBDIRECTORIES)
foreach(dir IN LISTS puma_analysis_dirs)
  get_property(dir_targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  foreach(t IN LISTS dir_targets)
    get_target_property(t_type ${t} TYPE)
    if(t_type STREQUAL "EXECUTABLE")
      list(APPEND PUMA_INSTALLED_PROGRAMS ${t})
    endif()
  endforeach()
endforeach()
install(TARGETS ${PUMA_INSTALLED_PROGRAMS} RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# --- the data --------------------------------------------------------------------------------
install(FILES ${PROJECT_SOURCE_DIR}/lib/puma560/model/puma560_akb.json DESTINATION ${PUMA_INSTALL_DATADIR}
        COMPONENT data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/scenarios/ DESTINATION ${PUMA_INSTALL_DATADIR}/scenarios
        COMPONENT data)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/tests/golden/traces/
        DESTINATION ${PUMA_INSTALL_DATADIR}/tests/golden/traces COMPONENT data)
# The plot script finds its default model file at ../lib/puma560/model/puma560_akb.json of its own
# folder; a relative link there keeps one copy of the data file.
install(PROGRAMS ${PROJECT_SOURCE_DIR}/tools/plot-experiment DESTINATION ${PUMA_INSTALL_DATADIR}/tools
        COMPONENT data)
install(FILES ${PROJECT_SOURCE_DIR}/tools/README-plot.md DESTINATION ${PUMA_INSTALL_DATADIR}/tools
        COMPONENT data)
install(CODE "
  set(puma_link \"\$ENV{DESTDIR}\${CMAKE_INSTALL_PREFIX}/${PUMA_INSTALL_DATADIR}/lib/puma560/model/puma560_akb.json\")
  message(STATUS \"Installing: \${puma_link} -> ../../../puma560_akb.json\")
  get_filename_component(puma_link_dir \"\${puma_link}\" DIRECTORY)
  file(MAKE_DIRECTORY \"\${puma_link_dir}\")
  file(REMOVE \"\${puma_link}\")
  file(CREATE_LINK ../../../puma560_akb.json \"\${puma_link}\" SYMBOLIC)" COMPONENT data)
# On the PATH: a two-line wrapper that runs the script from its data tree.
file(WRITE ${PROJECT_BINARY_DIR}/cmake/puma-plot-experiment
     "#!/bin/sh\n# Installed by puma560: the experiment figures (tools/README-plot.md).\n"
     "exec \"$(dirname \"$0\")/../${PUMA_INSTALL_DATADIR}/tools/plot-experiment\" \"$@\"\n")
install(PROGRAMS ${PROJECT_BINARY_DIR}/cmake/puma-plot-experiment DESTINATION ${CMAKE_INSTALL_BINDIR}
        COMPONENT runtime)

# --- documentation ---------------------------------------------------------------------------
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)
install(FILES ${PROJECT_SOURCE_DIR}/analysis/README.md DESTINATION ${CMAKE_INSTALL_DOCDIR}
        COMPONENT runtime RENAME README-analysis.md)

# singularity_map: det J check, CGAL arrangement of the singular curves (the aspects), grid
# cross-check, non-cuspidality check and Cartesian images (issue 6). The analysis is a
# library (singularity_map_lib) so tests/analysis/singularity_map can call its parts;
# main.cpp parses options and writes the files. CGAL (Debian libcgal-dev, header-only;
# its CGAL::CGAL target brings GMP and MPFR) is needed by arrangement.cpp alone, which is
# compiled in a target of its own so no other file pays CGAL's compile time.
find_package(Threads REQUIRED)
find_package(CGAL REQUIRED)

add_library(singularity_map_cgal STATIC arrangement.cpp)
target_include_directories(singularity_map_cgal PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(singularity_map_cgal PUBLIC puma560 PRIVATE CGAL::CGAL)
# Under UndefinedBehaviorSanitizer (preset asan): CGAL's arrangement iterators static_cast the
# DCEL's face records (Arr_face) to the arrangement's Face type, which derives from it without
# adding members. UBSan's vptr check reports every such cast as a bad downcast (CGAL issue
# #9140, open; the proposed fix annotates the same casts with no_sanitize). Only this file
# instantiates the arrangement, so only its vptr check is switched off; every other UBSan
# check and ASan stay on here too.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*undefined")
  set_source_files_properties(arrangement.cpp PROPERTIES COMPILE_OPTIONS "-fno-sanitize=vptr")
endif()

add_library(singularity_map_lib STATIC
  sampling.cpp
  determinant_check.cpp
  singular_curves.cpp
  grid_regions.cpp
  aspects.cpp
  cartesian_images.cpp
  svg_plots.cpp
  singularity_map.cpp
  report.cpp)
target_include_directories(singularity_map_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(singularity_map_lib PUBLIC puma560 singularity_map_cgal Threads::Threads
                      PRIVATE analysis_common nlohmann_json::nlohmann_json)

add_executable(singularity_map main.cpp)
target_link_libraries(singularity_map PRIVATE singularity_map_lib analysis_common puma560)

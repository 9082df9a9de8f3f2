// Where the programs find the project's data: the scenario files, the golden sets and the
// model data file, laid out as in the source tree (scenarios/, tests/golden/traces/,
// lib/puma560/model/puma560_akb.json).
#pragma once

#include <filesystem>

namespace puma {

// The data tree of this program:
//  - an installed program (<prefix>/bin/NAME) uses <prefix>/share/puma560, the copy installed
//    with it (cmake/puma560Install.cmake), recognised by its scenarios/ folder;
//  - any other program (the build tree) uses the source tree it was built from.
// When neither exists, returns the source-tree path (the caller's "cannot read
// <path>/scenarios/..." error then names it). Command-line options (--source, --scenarios)
// override it in every program. Throws only std::bad_alloc.
std::filesystem::path data_directory();

// The installed data tree of a program at `executable` (<exe dir>/../share/puma560), whether
// or not it exists; data_directory() uses it for the running program.
std::filesystem::path installed_data_directory(const std::filesystem::path& executable);

// The source tree this library was built from (compile time).
std::filesystem::path build_source_directory();

}  // namespace puma

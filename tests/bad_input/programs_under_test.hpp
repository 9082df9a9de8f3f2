// What the bad-input tests share: every installed program and its built path (programs.hpp,
// generated), and the runner that starts one like a user (tests/support/run_program.hpp).
#pragma once

#include <string>

#include "programs.hpp"
#include "support/run_program.hpp"

namespace puma_bad_input_test {

using puma::testing::Outcome;
using puma::testing::run_program;
using puma::testing::slurp;
using puma::testing::TempDir;
using puma::testing::write_text;

// The built `puma`, first in kPrograms.
inline const std::string& puma_path() { return kPrograms.front().second; }

// The built path of `program`, "" when it is not one of kPrograms.
inline std::string path_of(const std::string& program) {
  for (const auto& [name, path] : kPrograms)
    if (name == program) return path;
  return "";
}

}  // namespace puma_bad_input_test

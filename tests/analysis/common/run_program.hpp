// Runs a built program under test (no shell) and captures what a user would see.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace puma_analysis_test {

struct Outcome {
  int exit_code = -1;
  std::string out, err;  // stdout, stderr
};

Outcome run_program(const std::string& binary, const std::vector<std::string>& args);

// A fresh directory for one test, removed at destruction.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

std::string slurp(const std::filesystem::path& p);
void write_text(const std::filesystem::path& p, const std::string& text);

}  // namespace puma_analysis_test

// The singularity_map binary end to end, with tiny sample counts: files, format, exit
// statuses, and the same output for any thread count.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace {

namespace fs = std::filesystem;

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A fresh directory, removed at destruction.
class TempDir {
 public:
  TempDir() {
    std::string tmpl = (fs::temp_directory_path() / "singularity_map_test_XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("mkdtemp failed");
    path_ = tmpl;
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

struct Outcome {
  int exit_code = -1;
  std::string out, err;
};

// Runs the binary (no shell), capturing stdout and stderr through files.
Outcome run_program(const std::string& binary, const std::vector<std::string>& args) {
  const TempDir io;
  const fs::path out_path = io.path() / "stdout", err_path = io.path() / "stderr";
  std::vector<std::string> argv_s = {binary};
  argv_s.insert(argv_s.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : argv_s) argv.push_back(a.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  if (pid < 0) throw std::runtime_error("fork failed");
  if (pid == 0) {
    const int fo = open(out_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    const int fe = open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
    if (fo < 0 || fe < 0 || dup2(fo, 1) < 0 || dup2(fe, 2) < 0) _exit(126);
    execv(argv[0], argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
  }
  Outcome r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  r.out = slurp(out_path);
  r.err = slurp(err_path);
  return r;
}

const std::vector<std::string> kSmall = {"--samples", "300", "--grid", "200", "--tolerance", "1e-5"};

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

TEST(SingularityMapProgram, WritesItsFilesAndSummary) {
  const TempDir dir;
  const auto r = run_program(SINGULARITY_MAP_BINARY, with(kSmall, {"--out", dir.path().string()}));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (const char* f : {"singularity_map.json", "curves.csv", "aspect_map.svg", "cartesian_section.svg",
                        "shoulder_cylinder.off", "elbow_sphere_stretched.off", "elbow_sphere_folded.off"})
    EXPECT_TRUE(std::filesystem::is_regular_file(dir.path() / f)) << f;
  const auto j = nlohmann::json::parse(slurp(dir.path() / "singularity_map.json"));
  EXPECT_EQ(j["format"], "puma560-singularity-map/1");
  EXPECT_EQ(j["arrangement"]["faces"], 6);
  EXPECT_EQ(j["grid_check"]["regions"], 6);
  EXPECT_EQ(j["aspects_in_joint_space"], 12);
  EXPECT_EQ(j["aspects"].size(), 6u);
  for (const char* v : {"determinant_matches", "refinement_stable", "grid_agrees", "labels_constant", "non_cuspidal"})
    EXPECT_TRUE(j["verdicts"][v].get<bool>()) << v;
  EXPECT_NE(r.out.find("6 faces"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("non-cuspidality"), std::string::npos);  // progress on stderr
  EXPECT_EQ(slurp(dir.path() / "shoulder_cylinder.off").rfind("OFF\n", 0), 0u);
}

TEST(SingularityMapProgram, OutputDoesNotDependOnTheThreadCount) {
  const TempDir a, b;
  const auto r1 = run_program(SINGULARITY_MAP_BINARY, with(kSmall, {"--threads", "1", "--out", a.path().string()}));
  const auto r2 = run_program(SINGULARITY_MAP_BINARY, with(kSmall, {"--threads", "2", "--out", b.path().string()}));
  ASSERT_EQ(r1.exit_code, 0) << r1.err;
  ASSERT_EQ(r2.exit_code, 0) << r2.err;
  for (const char* f : {"singularity_map.json", "aspect_map.svg", "shoulder_cylinder.off"})
    EXPECT_EQ(slurp(a.path() / f), slurp(b.path() / f)) << f;
  EXPECT_EQ(r1.out, r2.out);
}

TEST(SingularityMapProgram, BadInputExitsWithStatus2) {
  const TempDir dir;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"--samples", "0"}, {"--threads", "two"}, {"--grid", "3"}, {"--tolerance", "-1"},
        {"--bogus"}, {"--seed"}, {"--model", (dir.path() / "missing.json").string()}}) {
    const auto r = run_program(SINGULARITY_MAP_BINARY, with(args, {"--out", dir.path().string()}));
    EXPECT_EQ(r.exit_code, 2) << args[0] << ": " << r.err;
    EXPECT_NE(r.err.find("singularity_map: "), std::string::npos);
  }
}

}  // namespace

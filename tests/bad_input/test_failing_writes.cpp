// README.md, "Bad input", row "a write that fails": every program checks every write, to
// standard output and to files. Stdout on a full device (/dev/full) or closed (`>&-`), a file
// larger than the file-size limit (ulimit -f, which holds for root, unlike permissions), an
// output file whose name is taken by a folder: exit status 2 and a message naming what could
// not be written, never exit 0 with a result that did not arrive (check-dh saying PASS beside
// a 0-byte check_dh.md).
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "programs_under_test.hpp"
#include "run_hostile.hpp"

namespace puma_bad_input_test {
namespace {

namespace fs = std::filesystem;

// planar_dnl_case1 cut to its first `end_s` seconds, logged every 10 ms.
std::string short_scenario(const TempDir& dir, double end_s = 0.05) {
  std::ifstream f(std::string(PUMA_SCENARIO_DIR) + "/planar_dnl_case1.json");
  nlohmann::json j = nlohmann::json::parse(f);
  j["simulation"]["end_time_s"] = end_s;
  j["simulation"]["log_interval_s"] = 0.01;
  const std::string path = (dir.path() / "short.json").string();
  write_text(path, j.dump(2));
  return path;
}

std::string joined(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) s += a + " ";
  return s;
}

// Exit 2 with a message holding `named` and `reason`; else the failure, naming `what`.
::testing::AssertionResult failed_write(const Outcome& r, const std::string& what,
                                        const std::string& named, const std::string& reason) {
  if (r.exit_code != 2)
    return ::testing::AssertionFailure()
           << what << ": exit " << r.exit_code << "\nstderr: " << r.err;
  for (const std::string& part : {named, reason})
    if (r.err.find(part) == std::string::npos)
      return ::testing::AssertionFailure()
             << what << ": stderr lacks '" << part << "'\nstderr: " << r.err;
  return ::testing::AssertionSuccess();
}

TEST(BadInput, EveryPumaCommandReportsAStandardOutputItCouldNotWrite) {
  const TempDir dir;
  const std::string scenario = short_scenario(dir);
  const std::vector<std::vector<std::string>> runs = {
      {"--help"},
      {"--version"},
      {"fk", "--help"},
      {"fk", "--q", "0.1 0.2 0.3 0.4 0.5 0.6"},
      {"fk", "--q", "0.1 0.2 0.3 0.4 0.5 0.6", "--json"},
      {"ik", "--pose", "1 0 0 0.5 0 1 0 0.1 0 0 1 0.3"},
      {"jac", "--q", "0.1 0.2 0.3 0.4 0.5 0.6"},
      {"dyn", "--q", "0.1 0.2 0.3 0.4 0.5 0.6", "--qd", "0 0 0 0 0 0", "--qdd", "0 0 0 0 0 0"},
      {"check-dh"},
      {"verify", "--samples", "5"},
      {"sim", scenario},
      {"sim", scenario, "--out", (dir.path() / "sim").string()}};
  for (const auto& [device, reason] :
       {std::pair{StandardOutput::full_device, "No space left on device"},
        std::pair{StandardOutput::closed, "Bad file descriptor"}})
    for (const std::vector<std::string>& args : runs) {
      const Outcome r = run_program(puma_path(), args, standard_output(device));
      const std::string program = args[0].rfind("--", 0) == 0 ? "puma" : "puma " + args[0];
      EXPECT_TRUE(
          failed_write(r, joined(args), program + ": cannot write to standard output", reason));
    }
}

TEST(BadInput, EveryProgramReportsAStandardOutputItCouldNotWrite) {
  for (const auto& [program, path] : kPrograms)
    for (const StandardOutput device : {StandardOutput::full_device, StandardOutput::closed}) {
      const Outcome r = run_program(path, {"--help"}, standard_output(device));
      EXPECT_TRUE(
          failed_write(r, program + " --help", program + ": cannot write to standard output", ""));
    }
}

// The commands that write files with --out DIR, each quick; `file` is one they write.
struct FileWriter {
  std::vector<std::string> args;  // before "--out DIR"
  std::string file;
};

std::vector<FileWriter> file_writers(const TempDir& dir) {
  return {{{"check-dh"}, "check_dh.json"},
          {{"verify", "--samples", "5"}, "summary.json"},
          {{"sim", short_scenario(dir)}, "trace.csv"},
          {{"report", "--only", "check_dh", "--quiet"}, "check_dh.json"}};
}

TEST(BadInput, AFileLargerThanTheFileSizeLimitIsAFailedWriteNamingIt) {
  // 600 bytes: the IN_PROGRESS mark fits, none of the results does.
  const TempDir dir;
  for (const FileWriter& w : file_writers(dir)) {
    const fs::path out = dir.path() / ("out_" + w.args[0]);
    std::vector<std::string> args = w.args;
    args.insert(args.end(), {"--out", out.string()});
    const Outcome r = run_program(puma_path(), args, file_size_limit(600));
    EXPECT_TRUE(failed_write(r, joined(args), w.file + "': File too large", "cannot write"));
    EXPECT_EQ(r.out.find("PASS"), std::string::npos) << joined(args) << "\n" << r.out;
    EXPECT_TRUE(fs::exists(out / "IN_PROGRESS")) << joined(args);
    for (const auto& e : fs::recursive_directory_iterator(out))
      EXPECT_FALSE(e.is_regular_file() && fs::file_size(e.path()) == 0)
          << joined(args) << ": an empty " << e.path();
  }
}

TEST(BadInput, AnOutputFileWhoseNameIsAFolderIsAFailedWriteNamingIt) {
  const TempDir dir;
  for (const FileWriter& w : file_writers(dir)) {
    const fs::path out = dir.path() / ("out_" + w.args[0]);
    // `puma report` empties a step's folder before the step runs: the folder in the way is
    // one of the report's own documents.
    const fs::path taken = w.args[0] == "report" ? out / "index.html" : out / w.file;
    fs::create_directories(taken);
    std::vector<std::string> args = w.args;
    args.insert(args.end(), {"--out", out.string()});
    const Outcome r = run_program(puma_path(), args);
    EXPECT_TRUE(
        failed_write(r, joined(args), "cannot write '" + taken.string() + "'", "directory"));
    EXPECT_EQ(r.out.find("PASS"), std::string::npos) << joined(args) << "\n" << r.out;
  }
}

// A device, pipe or socket named as an output file is refused, never replaced by a regular
// file: renaming the finished file over it would turn /dev/null or a FIFO a reader waits on into
// a plain file (a hostile-user pass found `equation_audit --errata /dev/full` doing it). Files
// inside an --out folder are the program's own and are removed before a run writes them anew.
TEST(BadInput, AnOutputFileWhoseNameIsAPipeIsAFailedWriteThatLeavesThePipe) {
  const std::string equation_audit = path_of("equation_audit");
  ASSERT_FALSE(equation_audit.empty());
  const TempDir dir;
  const fs::path pipe = dir.path() / "errata.md";
  ASSERT_EQ(mkfifo(pipe.c_str(), 0600), 0) << pipe;
  const std::vector<std::string> args = {
      "--samples", "1",          "--quiet", "--out", (dir.path() / "out").string(),
      "--errata",  pipe.string()};
  const Outcome r = run_program(equation_audit, args);
  EXPECT_TRUE(failed_write(r, "equation_audit " + joined(args),
                           "cannot write '" + pipe.string() + "'", "device, pipe or socket"));
  EXPECT_TRUE(fs::is_fifo(pipe)) << pipe << " was replaced";
}

TEST(BadInput, AnAnalysisProgramReportsAFileItCouldNotWrite) {
  // equation_audit: the quickest of the analysis programs; they share the file writer
  // (analysis/common/output.hpp) and its exit status (run_main).
  const std::string equation_audit = path_of("equation_audit");
  ASSERT_FALSE(equation_audit.empty());
  const TempDir dir;
  const fs::path out = dir.path() / "out";
  const std::vector<std::string> args = {"--samples", "2", "--quiet", "--out", out.string()};
  const Outcome limited = run_program(equation_audit, args, file_size_limit(600));
  EXPECT_TRUE(failed_write(limited, "equation_audit under a 600-byte limit",
                           "equation_audit: cannot write", "File too large"));
  fs::create_directories(out / "equation_audit.md");
  const Outcome taken = run_program(equation_audit, args);
  EXPECT_TRUE(failed_write(taken, "equation_audit, equation_audit.md a folder",
                           "cannot write '" + (out / "equation_audit.md").string() + "'",
                           "directory"));
}

}  // namespace
}  // namespace puma_bad_input_test

// Reading a data file from disk (lib/puma560/io/data_file.hpp), through the two loaders that use
// it: a path that is not a regular file, or a file larger than the limit, is refused before it is
// opened, naming the file; a symbolic link to a regular file is followed.
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "puma560/io/data_file.hpp"
#include "puma560/model/model.hpp"
#include "puma560/scenario/scenario.hpp"
#include "support/error_message.hpp"

namespace puma {
namespace {

namespace fs = std::filesystem;

// A fresh folder for one test.
class TempFolder {
 public:
  TempFolder() {
    path_ = fs::temp_directory_path() /
            ("puma_data_file_test_" + std::to_string(::getpid()) + "_" +
             ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(path_);
    fs::create_directories(path_);
  }
  ~TempFolder() { fs::remove_all(path_); }
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

std::string model_error(const std::string& path) {
  return puma::testing::error_message<ModelError>([&] { (void)load_model_file(path); });
}

std::string scenario_error(const std::string& path) {
  return puma::testing::error_message<ScenarioError>([&] { (void)load_scenario_file(path); });
}

TEST(DataFile, ADirectoryIsRefusedNamingIt) {
  const TempFolder dir;
  const std::string d = (dir.path() / "model.json").string();
  fs::create_directories(d);
  EXPECT_EQ(model_error(d),
            d + ": is a directory, not a regular file (a model data file must be a file)");
  EXPECT_EQ(scenario_error(d),
            d + ": is a directory, not a regular file (a scenario file must be a file)");
}

TEST(DataFile, AFifoIsRefusedWithoutBlocking) {
  const TempFolder dir;
  const std::string fifo = (dir.path() / "pipe.json").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // Opening it would wait for a writer: the check comes before the open.
  EXPECT_EQ(
      model_error(fifo),
      fifo + ": is a FIFO (named pipe), not a regular file (a model data file must be a file)");
  EXPECT_NE(scenario_error(fifo).find(fifo + ": is a FIFO"), std::string::npos);
}

TEST(DataFile, ADeviceIsRefused) {
  // /dev/zero never ends: read whole, it was std::bad_alloc.
  EXPECT_EQ(model_error("/dev/zero"),
            "/dev/zero: is a character device, not a regular file (a model data file must be a "
            "file)");
  EXPECT_NE(scenario_error("/dev/null").find("/dev/null: is a character device"),
            std::string::npos);
}

TEST(DataFile, AFileLargerThanTheLimitIsRefusedUnread) {
  const TempFolder dir;
  const fs::path big = dir.path() / "big.json";
  std::ofstream(big).put('{');
  fs::resize_file(big, io::kMaxDataFileBytes + 1);  // sparse: nothing is written
  EXPECT_EQ(model_error(big.string()), big.string() +
                                           ": is 16777217 bytes, larger than the 16 MiB "
                                           "limit of a model data file");
  EXPECT_NE(scenario_error(big.string()).find("larger than the 16 MiB limit"), std::string::npos);
  // A file at the limit is read (and then parsed: here, not valid JSON).
  fs::resize_file(big, io::kMaxDataFileBytes);
  EXPECT_NE(model_error(big.string()).find("not valid JSON"), std::string::npos);
  // Any limit: the read itself is bounded too.
  const io::DataFileText t = io::try_read_data_file(big.string(), 1000, "test file");
  EXPECT_EQ(t.error, big.string() +
                         ": is 16777216 bytes, larger than the 1000 bytes limit of a "
                         "test file");
  EXPECT_TRUE(t.text.empty());
}

TEST(DataFile, AMissingFileIsNamedWithTheReason) {
  EXPECT_EQ(model_error("/nonexistent/model.json"),
            "/nonexistent/model.json: cannot open the model data file: No such file or directory");
  EXPECT_EQ(scenario_error("/nonexistent/s.json"),
            "/nonexistent/s.json: cannot open the scenario file: No such file or directory");
}

TEST(DataFile, ASymbolicLinkToARegularFileIsFollowed) {
  const TempFolder dir;
  const fs::path link = dir.path() / "link.json";
  fs::create_symlink(PUMA_SOURCE_DIR "/lib/puma560/model/puma560_akb.json", link);
  EXPECT_EQ(model_error(link.string()), "");
  const fs::path to_dir = dir.path() / "to_dir.json";
  fs::create_directory_symlink(dir.path(), to_dir);
  EXPECT_NE(model_error(to_dir.string()).find("is a directory"), std::string::npos);
}

TEST(DataFile, SizesAreStatedInBinaryUnits) {
  EXPECT_EQ(io::size_text(io::kMaxDataFileBytes), "16 MiB");
  EXPECT_EQ(io::size_text(512 * 1024), "512 KiB");
  EXPECT_EQ(io::size_text(1000), "1000 bytes");
}

}  // namespace
}  // namespace puma

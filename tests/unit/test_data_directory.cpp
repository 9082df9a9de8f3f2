// lib/puma560/model/data_directory: where the programs find scenarios and golden sets. The
// installed case (a program in <prefix>/bin reading <prefix>/share/puma560) is exercised end to end
// by package.install_and_downstream.
#include <gtest/gtest.h>

#include <filesystem>

#include "puma560/model/data_directory.hpp"

namespace fs = std::filesystem;

TEST(DataDirectory, InstalledDataSitsBesideTheBinFolder) {
  EXPECT_EQ(puma::installed_data_directory("/opt/robot/bin/thesis_claims"),
            fs::path("/opt/robot/share/puma560"));
  EXPECT_EQ(puma::installed_data_directory("/usr/local/bin/puma"),
            fs::path("/usr/local/share/puma560"));
}

TEST(DataDirectory, BuildTreeProgramUsesTheSourceTreeItWasBuiltFrom) {
  // This test binary lives in the build tree, which has no share/puma560 beside its folder.
  EXPECT_EQ(puma::build_source_directory(), fs::path(PUMA_SOURCE_DIR));
  EXPECT_EQ(puma::data_directory(), fs::path(PUMA_SOURCE_DIR));
  EXPECT_TRUE(fs::is_regular_file(puma::data_directory() / "scenarios" / "planar_dnl_case1.json"));
  EXPECT_TRUE(fs::is_directory(puma::data_directory() / "tests" / "golden" / "traces"));
}

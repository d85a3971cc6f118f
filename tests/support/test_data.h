// Where the tests find data. Real sensor clouds live outside the repository, in
// ../shared/data/real (override with the FOOTHOLD_REAL_DATA environment variable). When the
// folder is missing, real-data tests skip with a message, unless FOOTHOLD_REQUIRE_REAL_DATA=1
// (set by .ci/run), in which case they fail.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

namespace foothold::test {

/// The folder of real clouds, or an empty path when it does not exist.
std::filesystem::path RealDataDir();
/// Whether a missing real-data folder is a failure (FOOTHOLD_REQUIRE_REAL_DATA=1).
bool RealDataRequired();
/// The repository's source folder and the build folder.
std::filesystem::path SourceDir();
std::filesystem::path BinaryDir();
/// A fresh, empty temporary folder for one test.
std::filesystem::path MakeTempDir(const std::string& name);

}  // namespace foothold::test

/// Declares `var` as the real cloud `file`, or skips (or fails, in CI) the test when missing.
#define FOOTHOLD_REAL_DATA_FILE(var, file)                                                   \
  const std::filesystem::path var = ::foothold::test::RealDataDir() / (file);                \
  if (::foothold::test::RealDataDir().empty() || !std::filesystem::exists(var)) {            \
    if (::foothold::test::RealDataRequired()) {                                              \
      FAIL() << "real data file " << (file) << " is missing (FOOTHOLD_REQUIRE_REAL_DATA=1)"; \
    }                                                                                        \
    GTEST_SKIP() << "real data file " << (file)                                              \
                 << " not found: set FOOTHOLD_REAL_DATA or add ../shared/data/real";         \
  }

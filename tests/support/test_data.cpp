#include "support/test_data.h"

#include <cstdlib>
#include <random>

namespace foothold::test {

std::filesystem::path RealDataDir() {
  const char* env = std::getenv("FOOTHOLD_REAL_DATA");
  const std::filesystem::path dir = env != nullptr ? env : FOOTHOLD_REAL_DATA_DIR;
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return {};
  return std::filesystem::canonical(dir, ec);
}

bool RealDataRequired() {
  const char* env = std::getenv("FOOTHOLD_REQUIRE_REAL_DATA");
  return env != nullptr && std::string(env) == "1";
}

std::filesystem::path SourceDir() { return FOOTHOLD_SOURCE_DIR; }
std::filesystem::path BinaryDir() { return FOOTHOLD_BINARY_DIR; }

std::filesystem::path MakeTempDir(const std::string& name) {
  std::random_device rd;
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() / ("foothold_" + name + "_" + std::to_string(rd()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace foothold::test

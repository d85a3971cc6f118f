#include "support/run_command.h"

#include <sys/wait.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "support/test_data.h"

namespace foothold::test {

CommandResult RunCommand(const std::string& command) {
  const std::filesystem::path dir = MakeTempDir("cmd");
  const std::filesystem::path err_path = dir / "stderr.txt";
  CommandResult result;
  FILE* pipe = popen((command + " 2>" + err_path.string()).c_str(), "r");
  if (pipe == nullptr) return result;
  char buffer[4096];
  std::size_t n;
  while ((n = fread(buffer, 1, sizeof(buffer), pipe)) > 0) result.out.append(buffer, n);
  const int status = pclose(pipe);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::ifstream err(err_path);
  std::stringstream ss;
  ss << err.rdbuf();
  result.err = ss.str();
  std::filesystem::remove_all(dir);
  return result;
}

}  // namespace foothold::test

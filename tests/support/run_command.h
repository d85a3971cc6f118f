// Runs a shell command (for CLI end-to-end tests) and captures what it prints.
#pragma once

#include <string>

namespace foothold::test {

struct CommandResult {
  int exit_code = -1;
  std::string out;  ///< stdout
  std::string err;  ///< stderr
};

/// Runs `command` through /bin/sh.
CommandResult RunCommand(const std::string& command);

}  // namespace foothold::test

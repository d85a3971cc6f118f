// The message of what a call throws, for tests that check an error's exact words.
#pragma once

#include <exception>
#include <functional>
#include <string>

namespace foothold::test {

/// what() of the exception `call` throws, or "(no throw)".
inline std::string ThrownMessage(const std::function<void()>& call) {
  try {
    call();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no throw)";
}

}  // namespace foothold::test

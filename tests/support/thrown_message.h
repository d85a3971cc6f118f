// The message of what a call throws, for tests that check an error's exact words.
#pragma once

#include <exception>
#include <functional>
#include <string>

namespace foothold::test {

/// what() of the exception of type E `call` throws, or "(no throw)" (an exception of another
/// type escapes).
template <typename E = std::exception>
std::string ThrownMessage(const std::function<void()>& call) {
  try {
    call();
  } catch (const E& e) {
    return e.what();
  }
  return "(no throw)";
}

}  // namespace foothold::test

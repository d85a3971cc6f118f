// Private: numbers written as text for the writers, shortest form that reads back exactly.
#pragma once

#include <charconv>
#include <string>

namespace foothold::internal {

/// Appends the shortest decimal text that std::from_chars reads back as exactly `value`
/// ("nan", "inf", "-inf" for the non-finite values).
template <typename T>
void AppendNumber(std::string* out, T value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
  out->append(buffer, result.ptr);
}

}  // namespace foothold::internal

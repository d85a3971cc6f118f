// foothold's one error policy.
//
// Library code never prints, aborts or exits. Bad input throws:
//  - std::invalid_argument for a value that breaks a documented rule; the message names the
//    field, the value and the rule, e.g. "Patch.d[0] = -1: must be > 0 (circle radius, m)".
//  - foothold::ParseError (a std::runtime_error) for a file or text that cannot be read; the
//    message names the source (file name) and where in it the problem is.
// Numerical outcomes that are not errors (a fit that does not converge, a foot that does not
// fit) are statuses in the result structs, never exceptions.
#pragma once

#include <charconv>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace foothold {

/// Thrown when a file or text cannot be parsed; what() names the source and the location.
class ParseError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

namespace internal {

/// Values as they appear in messages; floating point in the shortest form that round-trips.
template <typename T>
std::string ToText(const T& value) {
  if constexpr (std::is_floating_point_v<T>) {
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof(buffer), value);
    return std::string(buffer, result.ptr);
  } else {
    std::ostringstream out;
    out << value;
    return out.str();
  }
}

}  // namespace internal

/// Throws std::invalid_argument("<field> = <value>: <rule>").
template <typename T>
[[noreturn]] void ThrowInvalid(std::string_view field, const T& value, std::string_view rule) {
  throw std::invalid_argument(std::string(field) + " = " + internal::ToText(value) + ": " +
                              std::string(rule));
}

/// Throws std::invalid_argument("<field> = <value>: <rule>") unless `condition` holds.
template <typename T>
void RequireValue(bool condition, std::string_view field, const T& value, std::string_view rule) {
  if (!condition) ThrowInvalid(field, value, rule);
}

}  // namespace foothold

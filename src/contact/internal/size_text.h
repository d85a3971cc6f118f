// Parsing the sizes in a foot's text form ("rect:0.20x0.10", "sphere:0.05").
#pragma once

#include <string_view>

namespace foothold::internal {

/// @throws std::invalid_argument("foot = \"<text>\": <rule>").
[[noreturn]] void ThrowFootText(std::string_view text, std::string_view rule);

/// The number `field` (the whole of it, a finite value > 0, in m).
/// @throws std::invalid_argument naming `text` and `rule` otherwise.
double ParseSize(std::string_view field, std::string_view text, std::string_view rule);

}  // namespace foothold::internal

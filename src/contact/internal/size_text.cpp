#include "contact/internal/size_text.h"

#include <charconv>
#include <cmath>
#include <string>

#include "foothold/common/error.h"

namespace foothold::internal {

void ThrowFootText(std::string_view text, std::string_view rule) {
  ThrowInvalid("foot", "\"" + std::string(text) + "\"", rule);
}

double ParseSize(std::string_view field, std::string_view text, std::string_view rule) {
  double value = 0.0;
  const char* begin = field.data();
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (field.empty() || ec != std::errc() || ptr != end || !std::isfinite(value) || !(value > 0.0)) {
    ThrowFootText(text, rule);
  }
  return value;
}

}  // namespace foothold::internal

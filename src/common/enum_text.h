// An enum read back from the text its ToString gives, for the JSON readers.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "foothold/common/error.h"

namespace foothold::internal {

/// The value e of E among its first `count` values (0 ... count - 1) with ToString(e) == text.
/// @throws std::invalid_argument naming `field`, the text and the allowed names otherwise.
template <typename E>
E EnumFromText(std::string_view text, std::size_t count, std::string_view field) {
  std::string allowed;
  for (std::size_t i = 0; i < count; ++i) {
    const E e = static_cast<E>(i);
    if (ToString(e) == text) return e;
    allowed += (i == 0 ? "\"" : ", \"") + std::string(ToString(e)) + "\"";
  }
  ThrowInvalid(field, "\"" + std::string(text) + "\"", "must be one of " + allowed);
}

}  // namespace foothold::internal

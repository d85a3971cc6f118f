// An enum read back from the text its ToString gives (internal): the configs, the command line
// and the JSON readers all read enum names through it.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "foothold/common/error.h"

namespace foothold::internal {

/// The value e of E among its first `count` values (0 ... count - 1) with ToString(e) == text:
/// the one reader of every enum's name, so that each enum's names are written once, in its
/// ToString.
/// @throws std::invalid_argument `<field> = "<text>": must be one of <name>, <name>, ...`
///     otherwise.
template <typename E>
E EnumFromText(std::string_view text, std::size_t count, std::string_view field) {
  std::string allowed;
  for (std::size_t i = 0; i < count; ++i) {
    const E e = static_cast<E>(i);
    if (ToString(e) == text) return e;
    allowed += (i == 0 ? "" : ", ") + std::string(ToString(e));
  }
  ThrowInvalid(field, "\"" + std::string(text) + "\"", "must be one of " + allowed);
}

}  // namespace foothold::internal

#pragma once

#include <string_view>

namespace foothold {

/// The library version, "MAJOR.MINOR.PATCH".
std::string_view Version();

}  // namespace foothold

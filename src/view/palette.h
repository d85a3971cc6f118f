// The views' colours, one table for the PNG picture and the markers (viewer.js holds the same
// values for the HTML page; tests/view/map_markers_test.cpp checks that they agree).
#pragma once

#include <cstdint>

namespace foothold::internal {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
};

inline constexpr Rgb kPatchRed{212, 42, 30};      // patches (viewer.js PATCH_RGB)
inline constexpr Rgb kSoleGreen{34, 170, 58};     // contact soles (SOLE_RGB)
inline constexpr Rgb kLeftBlue{47, 111, 223};     // a plan's left-foot soles (LEFT_RGB)
inline constexpr Rgb kRightOrange{240, 140, 30};  // a plan's right-foot soles (RIGHT_RGB)
inline constexpr Rgb kPointYellow{255, 212, 0};   // contact points (POINT_RGB)

}  // namespace foothold::internal

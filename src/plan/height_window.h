// The height window of a FootholdSource::Find (internal to the sources): its bounds may be
// infinite (open ends) but not NaN.
#pragma once

#include <cmath>
#include <string>

#include "foothold/common/error.h"

namespace foothold::internal {

/// @throws std::invalid_argument naming the height window if a bound is NaN.
inline void RequireNoNanWindow(double height_lo_m, double height_hi_m) {
  if (std::isnan(height_lo_m) || std::isnan(height_hi_m)) {
    RequireValue(false, "height window",
                 std::to_string(height_lo_m) + ", " + std::to_string(height_hi_m),
                 "must not be NaN (m; an infinite bound is an open end)");
  }
}

}  // namespace foothold::internal

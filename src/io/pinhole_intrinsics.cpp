#include "foothold/io/pinhole_intrinsics.h"

#include <cmath>

#include "foothold/common/error.h"

namespace foothold {

void PinholeIntrinsics::Validate() const {
  RequireValue(std::isfinite(fx) && fx > 0, "PinholeIntrinsics.fx", fx,
               "must be finite and > 0 (pixels)");
  RequireValue(std::isfinite(fy) && fy > 0, "PinholeIntrinsics.fy", fy,
               "must be finite and > 0 (pixels)");
  RequireValue(std::isfinite(cx), "PinholeIntrinsics.cx", cx, "must be finite (pixels)");
  RequireValue(std::isfinite(cy), "PinholeIntrinsics.cy", cy, "must be finite (pixels)");
}

}  // namespace foothold

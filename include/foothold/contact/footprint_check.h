// The sole's footprint against the cloud: which cells of the footprint the sensor saw, which hold
// the sole, and how many points rise over it (the pipeline's footprint check, pipeline.h).
#pragma once

#include <cstddef>

namespace foothold {

/// The footprint's cells (of about PipelineOptions::footprint_cell_m) against the cloud.
struct FootprintCheck {
  std::size_t cells = 0;          ///< Footprint cells (their centre in the footprint).
  std::size_t unseen = 0;         ///< Cells without a cloud point within reach of the sole.
  std::size_t supported = 0;      ///< Cells with a point within the support distance of the sole.
  bool centre_supported = false;  ///< The sole centre is inside the supported cells' hull.
  /// Points over the footprint more than the bump height (PipelineOptions::bump_sigmas) above
  /// the sole (and within reach): a rock or an edge under part of the sole, which the positive
  /// residual's RMS over the whole footprint can dilute.
  std::size_t points_high = 0;
  /// Points beside the footprint, more than the bump height above the sole (and within reach),
  /// whose shadow from the sensor falls on the footprint within their own height behind them:
  /// footprint ground hidden behind something that may reach under the sole (the far flank of a
  /// rock next to it), which the sensor could not see.
  std::size_t points_shadowing = 0;
};

}  // namespace foothold

// What the planner needs of a map entry beyond its patch (internal): whether the map calls it
// stable, and its positive residual.
#pragma once

#include "foothold/map/patch_map.h"

namespace foothold::internal {

struct MapEntryFacts {
  bool stable = false;
  double positive_residual_m = 0.0;
  bool risky = false;
};

/// The facts of `entry` (a map file's patch: its contact's "stable", "positive_residual" and
/// "risky"; an entry without them is not stable).
MapEntryFacts MapEntryFactsOf(const MapPatch& entry);

}  // namespace foothold::internal

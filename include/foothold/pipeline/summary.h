// What became of a pipeline run's seeds, counted by outcome and by the validation test that
// rejected them, and hints a user can act on when few seeds became footholds.
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "foothold/fitting/patch_fit.h"
#include "foothold/pipeline/pipeline.h"

namespace foothold {

struct SeedSummary {
  std::size_t seeds = 0;
  /// Seeds per SeedOutcome (indexed by its value).
  std::array<std::size_t, kSeedOutcomeCount> outcomes = {};
  /// Footholds that lost their map cell to a better one.
  std::size_t outranked = 0;
  /// Seeds without an accepted patch (kNoPatch, kRejected) per PatchRejection (by its value).
  std::array<std::size_t, kPatchRejectionCount> rejections = {};
  std::size_t count(SeedOutcome outcome) const {
    return outcomes[static_cast<std::size_t>(outcome)];
  }
  std::size_t count(PatchRejection rejection) const {
    return rejections[static_cast<std::size_t>(rejection)];
  }
};

/// The counts of `result`.
SeedSummary SummarizeSeeds(const PipelineResult& result);

/// Hints for a user, each one sentence naming the option to look at: none when at least a third
/// of the seeds became footholds, else one for each loss that took at least a third of the lost
/// seeds. `options` are those `result` was run with.
std::vector<std::string> SeedHints(const SeedSummary& summary, const PipelineResult& result,
                                   const PipelineOptions& options);

}  // namespace foothold

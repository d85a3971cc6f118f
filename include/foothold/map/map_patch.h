// One foothold of the patch map (patch_map.h): the environment patch, what the pipeline found
// about it (fit, contact, slope, sensor noise, footprint, score terms) as typed values, and where
// the foothold is. Each part but the patch is optional: a map built by hand may hold bare patches.
// map_json.h gives the JSON form of the map file (pipeline/map_file.h).
#pragma once

#include <optional>

#include <Eigen/Core>
#include <nlohmann/json.hpp>

#include "foothold/contact/contact_analysis.h"
#include "foothold/contact/footprint_check.h"
#include "foothold/fitting/fit_summary.h"
#include "foothold/map/score.h"
#include "foothold/patch/patch.h"

namespace foothold {

struct MapPatch {
  /// The environment patch.
  Patch patch;
  /// Where the foothold is, in W (m): the contact sole's centre, or the patch apex.
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  /// The sole's x axis in W for the contact (unit), or the patch's x axis.
  Eigen::Vector3d heading_W = Eigen::Vector3d::UnitX();
  /// Higher is better; see the pipeline's documentation for how it is computed.
  double score = 0.0;

  /// The fit that gave the patch.
  std::optional<FitSummary> fit = std::nullopt;
  /// The foot's contact analysis: containment, valid yaws and the contact (with its positive
  /// residual); in a map its contact is present.
  std::optional<ContactAnalysis> contact = std::nullopt;
  /// The angle between the sole normal and up (rad).
  std::optional<double> slope_rad = std::nullopt;
  /// The sensor's noise sigma at the seed (m).
  std::optional<double> noise_sigma_m = std::nullopt;
  /// The sole's footprint against the cloud.
  std::optional<FootprintCheck> footprint = std::nullopt;
  /// The score's factors (their product is `score`).
  std::optional<FootholdScore> score_terms = std::nullopt;

  /// Fields of a map entry read back that foothold does not know (an object, maybe empty); they
  /// are written back as they were.
  nlohmann::json extra = nlohmann::json::object();
};

}  // namespace foothold

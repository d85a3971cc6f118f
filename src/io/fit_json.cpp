#include "foothold/io/fit_json.h"

#include <cmath>
#include <string>

#include "foothold/io/patch_json.h"

namespace foothold {
namespace {

nlohmann::json NumberOrNull(double value) {
  return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr);
}

nlohmann::json CovarianceJson(const SurfaceFit& surface) {
  if (!surface.has_covariance) return nullptr;
  nlohmann::json rows = nlohmann::json::array();
  for (int i = 0; i < 8; ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (int j = 0; j < 8; ++j) row.push_back(NumberOrNull(surface.covariance(i, j)));
    rows.push_back(std::move(row));
  }
  return rows;
}

}  // namespace

nlohmann::json SeedFitToJson(const SeedFit& seed_fit) {
  const PatchFit& fit = seed_fit.fit;
  nlohmann::json out = fit.patch.has_value() ? PatchToJson(*fit.patch) : nlohmann::json::object();
  out["seed"] = {seed_fit.seed_W.x(), seed_fit.seed_W.y(), seed_fit.seed_W.z()};
  out["num_points"] = seed_fit.num_points;
  out["valid"] = fit.accepted();
  out["residual"] = NumberOrNull(fit.rms_distance_m);
  out["coverage"] = NumberOrNull(fit.coverage);
  out["curvature_extent"] = NumberOrNull(fit.curvature_extent);
  out["fit_status"] = std::string(ToString(fit.surface.status));
  out["iterations"] = fit.surface.iterations;
  out["covariance"] = CovarianceJson(fit.surface);
  if (!fit.accepted()) {
    out["rejected_by"] = {{"test", std::string(ToString(fit.rejection))},
                          {"value", NumberOrNull(fit.rejected_value)},
                          {"threshold", NumberOrNull(fit.rejected_threshold)},
                          {"message", fit.message}};
  }
  return out;
}

}  // namespace foothold

#include "foothold/map/score.h"

#include <algorithm>
#include <cmath>

#include "foothold/common/error.h"

namespace foothold {

void ScoreOptions::Validate() const {
  RequireValue(std::isfinite(positive_residual_scale_m) && positive_residual_scale_m > 0.0,
               "score.positive_residual_scale_m", positive_residual_scale_m,
               "must be a finite length > 0 (m)");
  RequireValue(std::isfinite(margin_scale_m) && margin_scale_m > 0.0, "score.margin_scale_m",
               margin_scale_m, "must be a finite length > 0 (m)");
  RequireValue(unstable_factor >= 0.0 && unstable_factor <= 1.0, "score.unstable_factor",
               unstable_factor, "must be in [0, 1]");
}

FootholdScore ScoreFoothold(double positive_residual_m, bool stable, double margin_m,
                            double slope_rad, double max_slope_rad, double fit_rms_m,
                            double max_residual_m, const ScoreOptions& options) {
  options.Validate();
  RequireValue(std::isfinite(positive_residual_m), "positive_residual_m", positive_residual_m,
               "must be finite");
  RequireValue(std::isfinite(margin_m), "margin_m", margin_m, "must be finite");
  RequireValue(std::isfinite(slope_rad), "slope_rad", slope_rad, "must be finite");
  RequireValue(std::isfinite(fit_rms_m), "fit_rms_m", fit_rms_m, "must be finite");
  RequireValue(std::isfinite(max_slope_rad) && max_slope_rad > 0.0, "max_slope_rad", max_slope_rad,
               "must be finite and > 0 (rad)");
  RequireValue(std::isfinite(max_residual_m) && max_residual_m > 0.0, "max_residual_m",
               max_residual_m, "must be finite and > 0 (m)");
  FootholdScore s;
  const double e = std::max(0.0, positive_residual_m) / options.positive_residual_scale_m;
  s.positive_residual = 1.0 / (1.0 + e * e);
  s.stability = stable ? 0.5 + 0.5 * std::min(1.0, std::max(0.0, margin_m) / options.margin_scale_m)
                       : options.unstable_factor;
  s.slope = 1.0 - 0.5 * std::clamp(slope_rad, 0.0, max_slope_rad) / max_slope_rad;
  s.fit = 1.0 - 0.5 * std::min(1.0, std::max(0.0, fit_rms_m) / max_residual_m);
  s.score = s.positive_residual * s.stability * s.slope * s.fit;
  return s;
}

}  // namespace foothold

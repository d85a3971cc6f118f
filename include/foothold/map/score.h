// The score of a foothold (docs/pipeline.md): how good a place for the foot a contact is, in
// (0, 1], higher is better. It is the product of four factors, each in (0, 1]:
//
//   score = f_pr * f_stab * f_slope * f_fit
//   f_pr    = 1 / (1 + (e_pr / s_pr)^2)             positive residual e_pr (m, RMS height of the
//                                                   cloud points above the sole), s_pr its scale
//                                                   (the paper's 3.17 mm risk threshold: a
//                                                   contact at the threshold gets 1/2)
//   f_stab  = 0.5 + 0.5 min(1, max(0, margin) / s_m)  for a stable contact (margin: the sole
//                                                   centre's distance inside the support
//                                                   polygon, m; s_m its scale), and
//             unstable_factor                        for an unstable one
//   f_slope = 1 - 0.5 slope / max_slope             slope: the angle between the sole normal and
//                                                   up (rad), in [0, max_slope]
//   f_fit   = 1 - 0.5 min(1, rms / max_residual)    rms: the patch's RMS point-to-surface
//                                                   distance (m), max_residual the fit's limit
//
// So a perfect foothold (no point above the sole, a full sole, level, an exact fit) scores 1; the
// slope and the fit can each at most halve the score, and the positive residual and instability
// can drive it towards 0 (the risks that made the paper's robot fall).
#pragma once

namespace foothold {

/// The scales of the score (see the file comment).
struct ScoreOptions {
  /// s_pr (m), > 0: the positive residual that halves the score. The paper's risk threshold.
  double positive_residual_scale_m = 3.17e-3;
  /// s_m (m), > 0: the support margin above which a stable contact gets the full f_stab = 1.
  /// 0.05 m: a 0.20 x 0.10 m sole in full contact (margin = half its width).
  double margin_scale_m = 0.05;
  /// f_stab of an unstable contact, in [0, 1].
  double unstable_factor = 0.1;

  /// @throws std::invalid_argument naming the option, value and rule.
  void Validate() const;
};

/// The four factors and their product.
struct FootholdScore {
  double positive_residual = 1.0;  ///< f_pr
  double stability = 1.0;          ///< f_stab
  double slope = 1.0;              ///< f_slope
  double fit = 1.0;                ///< f_fit
  double score = 1.0;              ///< the product
};

/// The score of a contact (see the file comment). Values out of their range are clamped
/// (a negative residual or slope counts as 0, a slope above max_slope_rad as max_slope_rad).
/// @throws std::invalid_argument if an input is not finite, max_slope_rad or max_residual_m is
///     not > 0, or options are invalid.
FootholdScore ScoreFoothold(double positive_residual_m, bool stable, double margin_m,
                            double slope_rad, double max_slope_rad, double fit_rms_m,
                            double max_residual_m, const ScoreOptions& options = {});

}  // namespace foothold

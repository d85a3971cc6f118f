// One seed's way through the pipeline (pipeline.h, stages 3 and 4), for a caller that chooses
// its own seeds: the footstep planner fits a patch where it wants to put a foot (the paper's
// seeds at predicted foot locations).
//
// A FootholdFinder holds what RunPipeline prepares once per frame: which way is up (given or
// EstimateUp), the neighborhood index, the sensor's noise model and the footprint grids. Then
// Fit(seed_W) is stage 3 at one point and Analyze(seed, heading_W) stage 4 (slope, contact at the
// valid yaw nearest the heading, positive residual, footprint check, stability, score), exactly
// as RunPipeline runs them for each of its seeds: RunPipeline is a FootholdFinder applied to its
// seeds.
#pragma once

#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "foothold/cloud/point_cloud.h"
#include "foothold/contact/foot.h"
#include "foothold/fitting/neighborhood.h"
#include "foothold/fitting/seed_fit.h"
#include "foothold/pipeline/gravity.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/pipeline/pipeline_options.h"

namespace foothold {

class FootholdFinder {
 public:
  /// Prepares up (options.up_W, else EstimateUp), the index and the noise model for `cloud`.
  /// `cloud` and `foot` are referenced, not copied: they must outlive the finder.
  /// @throws std::invalid_argument as options.Validate().
  FootholdFinder(const PointCloud& cloud, const Foot& foot, const PipelineOptions& options);
  ~FootholdFinder();
  FootholdFinder(const FootholdFinder&) = delete;
  FootholdFinder& operator=(const FootholdFinder&) = delete;

  const PointCloud& cloud() const { return cloud_; }
  const Foot& foot() const { return foot_; }
  const PipelineOptions& options() const { return options_; }
  /// The up used and how it was found.
  const UpEstimate& up() const { return up_; }
  /// The neighborhood radius r (m): options.radius_m, or the foot's default.
  double radius_m() const { return radius_m_; }
  /// Where patch normals point to (m, W): options.viewpoint_W or the cloud's sensor origin.
  const Eigen::Vector3d& viewpoint_W() const { return viewpoint_W_; }
  const NeighborhoodIndex& index() const { return index_; }
  /// The sensor's depth noise (m, one sigma) at p_W: floor + quadratic rho^2, rho the range.
  double NoiseSigma(const Eigen::Vector3d& p_W) const;
  /// The noise model's two terms (m and 1/m): the options' or the cloud kind's defaults.
  double noise_floor_m() const { return noise_floor_m_; }
  double noise_quadratic_per_m() const { return noise_quadratic_per_m_; }

  /// Stage 3 at seed_W (m, W; any point, usually a cloud point): the fit of the cloud points
  /// within radius_m of it, with the tests following the sensor's noise there. The result's
  /// outcome is only final when the fit gave no valid patch; Analyze completes it.
  /// @throws std::invalid_argument unless seed_W is finite.
  SeedResult Fit(const Eigen::Vector3d& seed_W) const;

  /// Stage 4 on a result of Fit: its outcome, slope, contact (at the valid yaw nearest heading_W;
  /// absent: options().heading_W, then the patch's x axis), footprint check and score.
  /// @throws std::invalid_argument if seed is null or heading_W is not finite.
  void Analyze(SeedResult* seed, const std::optional<Eigen::Vector3d>& heading_W) const;

  /// Analyze in its two parts, for a caller that can turn a contact down by its pose alone
  /// before the costly checks (the planner's step limits). PlaceContact sets the slope and the
  /// contact at the valid yaw nearest heading_W and returns true, or sets the final outcome
  /// (kNoPatch, kRejected, kTooSteep, kNoContact) and returns false. After a true, the contact's
  /// pose is final and its `stable` can only turn false, and the outcome is not yet final:
  /// CheckContact adds the positive residual, the footprint check, the stability tests, the
  /// score and the outcome kFoothold. Analyze(seed, h) is PlaceContact(seed, h), then
  /// CheckContact(seed) when it returned true.
  /// @throws std::invalid_argument as Analyze; CheckContact also unless the seed holds a
  ///     contact (a PlaceContact that returned true).
  bool PlaceContact(SeedResult* seed, const std::optional<Eigen::Vector3d>& heading_W) const;
  void CheckContact(SeedResult* seed) const;

  /// Analyze(Fit(seed_W), heading_W).
  SeedResult At(const Eigen::Vector3d& seed_W,
                const std::optional<Eigen::Vector3d>& heading_W) const;

  /// The time the constructor spent finding up and building the index (s, wall and processor).
  double up_s() const { return up_s_; }
  double up_cpu_s() const { return up_cpu_s_; }
  double index_s() const { return index_s_; }
  double index_cpu_s() const { return index_cpu_s_; }

 private:
  struct FootprintGrids;

  // The positive residual's risk threshold at a seed (m): the options' floor or risk_sigmas of
  // the seed's noise, whichever is larger.
  double ResidualThreshold(const SeedResult& seed) const;

  const PointCloud& cloud_;
  const Foot& foot_;
  PipelineOptions options_;
  double radius_m_ = 0.0;
  Eigen::Vector3d viewpoint_W_ = Eigen::Vector3d::Zero();
  // Set by the initializers of up_ and index_, so declared before them.
  double up_s_ = 0.0, up_cpu_s_ = 0.0, index_s_ = 0.0, index_cpu_s_ = 0.0;
  UpEstimate up_;
  NeighborhoodIndex index_;
  double noise_floor_m_ = 0.0;
  double noise_quadratic_per_m_ = 0.0;
  SeedFitOptions fit_options_;
  double reach_ball_m_ = 0.0;
  std::unique_ptr<FootprintGrids> grids_;
};

/// Stages 2 to 5 of the pipeline (pipeline.h) on a prepared finder: RunPipeline(cloud, foot,
/// options) is this on FootholdFinder(cloud, foot, options). For a caller that also wants the
/// finder (its noise model, its index) for the same frame. The total time includes the finder's
/// up and index times.
PipelineResult RunPipeline(const FootholdFinder& finder, const PipelineProgress& progress = {});

}  // namespace foothold

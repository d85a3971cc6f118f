#include "foothold/mapping/mapper.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <unordered_map>
#include <utility>
#include <vector>

#include "common/stage_clock.h"
#include "foothold/cloud/transform_cloud.h"
#include "foothold/common/error.h"
#include "foothold/map/ground_frame.h"
#include "foothold/pipeline/foothold_finder.h"
#include "mapping/frame_grid.h"

namespace foothold {
namespace {

constexpr double kRadPerDeg = M_PI / 180.0;
// Cells are keyed by integer ground coordinates, clamped as PatchMap clamps them, so that the
// mapper's cells are exactly the PatchMap's (same floor of the same products).
constexpr std::int64_t kRowStride = std::int64_t{1} << 32;

std::int64_t CellIndex(double g, double cell_m) {
  return static_cast<std::int64_t>(std::clamp(std::floor(g / cell_m), -2.0e9, 2.0e9));
}

// The median of `values` (reordered); NaN when empty.
double Median(std::vector<double>* values) {
  if (values->empty()) return std::numeric_limits<double>::quiet_NaN();
  const auto mid = values->begin() + static_cast<std::ptrdiff_t>(values->size() / 2);
  std::nth_element(values->begin(), mid, values->end());
  if (values->size() % 2 == 1) return *mid;
  return 0.5 * (*mid + *std::max_element(values->begin(), mid));
}

}  // namespace

struct Mapper::Entry {
  explicit Entry(MapPatch p) : patch(std::move(p)) {}
  MapPatch patch;
  Eigen::Vector3d n_W = Eigen::Vector3d::UnitZ();  // the sole normal
  Eigen::Vector2d g_G = Eigen::Vector2d::Zero();   // the sole centre on the ground
  std::int64_t ix = 0, iy = 0;                     // its cell
  double sigma_m = 0.0;                            // the sensor's noise there
  double range_m = 0.0;                            // its distance to its frame's sensor
  std::size_t frame = 0;                           // the frame it came from
  std::size_t observations = 1;                    // frames that saw it
  std::size_t seen_frame = 0;                      // the last frame that saw it again
  std::uint64_t order = 0;                         // when its cell was filled
  std::int64_t key() const { return ix * kRowStride + iy; }
};

struct Mapper::Store {
  std::optional<GroundFrame> ground;
  std::unordered_map<std::int64_t, Entry> cells;
  std::uint64_t next_order = 0;
  std::optional<PatchMap> cache;
};

// The rules one frame is fused by (mapper.h, steps 1-4), over the map's cells.
class Mapper::Fusion {
 public:
  using Cells = std::unordered_map<std::int64_t, Entry>;

  Fusion(Mapper& mapper, const FrameAnalysis& frame)
      : options_(mapper.options_),
        store_(*mapper.store_),
        cells_(mapper.store_->cells),
        ground_(*mapper.store_->ground),
        frame_(frame),
        k_(mapper.frames_),
        cell_size_m_(mapper.cell_size_m_),
        merge_m_(options_.merge_distance_m > 0.0 ? options_.merge_distance_m : 0.5 * cell_size_m_),
        cos_angle_(std::cos(options_.same_surface_angle_deg * kRadPerDeg)),
        pose_rad_(options_.pose_error_deg * kRadPerDeg),
        footprint_m_(mapper.foot_->FootprintRadius()),
        sensor_W_(frame.sensor_W),
        sensor_G_(ground_.Ground(sensor_W_)),
        grid_(frame.judge_points_W, ground_, footprint_m_),
        outline_S_(mapper.foot_->FootprintOutline(32)) {}

  Entry MakeEntry(const MapPatch& patch) const {
    Entry e(patch);
    e.n_W = SolePose(patch).R().col(2);
    e.g_G = ground_.Ground(patch.p_W);
    e.ix = CellIndex(e.g_G.x(), cell_size_m_);
    e.iy = CellIndex(e.g_G.y(), cell_size_m_);
    e.sigma_m = patch.noise_sigma_m.value_or(0.0);
    e.range_m = (patch.p_W - sensor_W_).norm();
    e.frame = k_;
    e.seen_frame = k_;
    return e;
  }

  // The pose check: the median offset of the frame's footholds from the map's of the same
  // surface nearby (mapper.h, MapUpdate::surface_offset_m).
  void CheckPose(const std::vector<Entry>& incoming, MapUpdate* update) const {
    std::vector<double> offsets, tolerances;
    for (const Entry& f : incoming) {
      ForEachNeighbour(f, [&](Cells::iterator it, bool) {
        const Entry& e = it->second;
        if ((e.g_G - f.g_G).norm() > cell_size_m_ || f.n_W.dot(e.n_W) < cos_angle_) return;
        offsets.push_back(e.n_W.dot(f.patch.p_W - e.patch.p_W));
        // The median offset averages the noise away: its tolerance is the pose error budget,
        // with two sigmas of noise to spare.
        tolerances.push_back(options_.pose_error_m + pose_rad_ * f.range_m +
                             2.0 * std::hypot(f.sigma_m, e.sigma_m));
      });
    }
    update->offset_samples = offsets.size();
    update->surface_offset_m = Median(&offsets);
    if (update->offset_samples < 10) return;
    const double typical_tol = Median(&tolerances);
    if (std::abs(update->surface_offset_m) <= typical_tol) return;
    update->pose_suspect = true;
    update->warning = "frame " + std::to_string(k_) + ": its surfaces lie " +
                      internal::ToText(std::round(update->surface_offset_m * 1000.0) / 1000.0) +
                      " m off the map's (median of " + std::to_string(update->offset_samples) +
                      " footholds; tolerance " +
                      internal::ToText(std::round(typical_tol * 1000.0) / 1000.0) +
                      " m): its pose may be off";
  }

  // Steps 1 and 2 for one of the frame's footholds, in the frame's map order.
  void Place(Entry f, MapUpdate* update) {
    const std::int64_t key = f.key();
    // Every foothold of the same surface within the merge distance, or in f's own cell.
    std::vector<Cells::iterator> matches;
    ForEachNeighbour(f, [&](Cells::iterator it, bool own_cell) {
      if ((own_cell || (it->second.g_G - f.g_G).norm() <= merge_m_) && SameSurface(f, it->second)) {
        matches.push_back(it);
      }
    });
    const auto occupant = cells_.find(key);
    if (matches.empty()) {
      if (occupant == cells_.end()) {
        ++update->added;
        f.order = store_.next_order++;
        cells_.emplace(key, std::move(f));
      } else if (Changed(occupant->second) || f.patch.score > occupant->second.patch.score) {
        ++update->replaced;
        f.order = occupant->second.order;
        occupant->second = std::move(f);
      } else {
        ++update->outranked;
      }
      return;
    }
    ++update->merged;
    const bool occupant_matches =
        std::find(matches.begin(), matches.end(), occupant) != matches.end();
    const bool cell_free = occupant == cells_.end() || occupant_matches ||
                           Changed(occupant->second) ||
                           f.patch.score > occupant->second.patch.score;
    const bool best = std::all_of(matches.begin(), matches.end(),
                                  [&](const Cells::iterator& m) { return Better(f, m->second); });
    if (!best || !cell_free) {
      // Seen again, and kept as it was.
      for (const Cells::iterator& m : matches) m->second.seen_frame = k_;
      const auto nearest = std::min_element(
          matches.begin(), matches.end(), [&](const Cells::iterator& a, const Cells::iterator& b) {
            return (a->second.g_G - f.g_G).norm() < (b->second.g_G - f.g_G).norm();
          });
      ++(*nearest)->second.observations;
      return;
    }
    // f supersedes them all; its cell keeps its place in the map's order.
    std::size_t observations = 0;
    for (const Cells::iterator& m : matches) {
      observations = std::max(observations, m->second.observations);
    }
    f.observations = observations + 1;
    f.order = occupant != cells_.end() ? occupant->second.order : store_.next_order++;
    for (const Cells::iterator& m : matches) {
      if (m != occupant) cells_.erase(m);
    }
    if (occupant != cells_.end()) {
      occupant->second = std::move(f);
    } else {
      cells_.emplace(key, std::move(f));
    }
  }

  // Step 3: what the frame shows changed; step 4: the rolling region.
  void Sweep(MapUpdate* update) {
    for (auto it = cells_.begin(); it != cells_.end();) {
      const Entry& e = it->second;
      if ((e.g_G - sensor_G_).norm() > options_.region_radius_m) {
        ++update->evicted;
        it = cells_.erase(it);
      } else if (e.frame != k_ && e.seen_frame != k_ && Changed(e)) {
        ++update->changed;
        it = cells_.erase(it);
      } else {
        ++it;
      }
    }
  }

 private:
  static const Pose& SolePose(const MapPatch& patch) {
    return patch.contact.has_value() && patch.contact->contact.has_value()
               ? patch.contact->contact->X_WS
               : patch.patch.pose();
  }

  // Calls visit(cell, own_cell) for each map cell in the 3 x 3 block around f's.
  template <typename Visit>
  void ForEachNeighbour(const Entry& f, const Visit& visit) const {
    for (std::int64_t dx = -1; dx <= 1; ++dx) {
      for (std::int64_t dy = -1; dy <= 1; ++dy) {
        const auto it = cells_.find((f.ix + dx) * kRowStride + f.iy + dy);
        if (it != cells_.end()) visit(it, dx == 0 && dy == 0);
      }
    }
  }

  // The same-surface tolerance between a newer and an older foothold (mapper_options.h).
  double Tolerance(double newer_sigma_m, double newer_range_m, double older_sigma_m) const {
    return options_.surface_sigmas * std::hypot(newer_sigma_m, older_sigma_m) +
           options_.pose_error_m + pose_rad_ * newer_range_m;
  }

  bool SameSurface(const Entry& newer, const Entry& older) const {
    if (newer.n_W.dot(older.n_W) < cos_angle_) return false;
    const double tol = Tolerance(newer.sigma_m, newer.range_m, older.sigma_m);
    const Eigen::Vector3d d_W = newer.patch.p_W - older.patch.p_W;
    return std::abs(older.n_W.dot(d_W)) <= tol && std::abs(newer.n_W.dot(d_W)) <= tol;
  }

  // Whether a keeps over b: the smaller noise sigma (within 10 %: equal), then the higher score.
  static bool Better(const Entry& a, const Entry& b) {
    if (a.sigma_m < 0.9 * b.sigma_m) return true;
    if (b.sigma_m < 0.9 * a.sigma_m) return false;
    return a.patch.score > b.patch.score;
  }

  bool InsideOutline(const Eigen::Vector2d& q) const {
    for (std::size_t i = 0; i < outline_S_.size(); ++i) {
      const Eigen::Vector2d& a = outline_S_[i];
      const Eigen::Vector2d& b = outline_S_[(i + 1) % outline_S_.size()];
      const Eigen::Vector2d ab = b - a, aq = q - a;
      if (ab.x() * aq.y() - ab.y() * aq.x() < 0.0) return false;
    }
    return true;
  }

  // Whether the frame shows the map foothold e changed (mapper.h, step 3): of the frame's
  // points over its sole's footprint (counter-clockwise outline in S), too few lie on the sole
  // plane, or too many above it.
  bool Changed(const Entry& e) const {
    const Pose& X_WS = SolePose(e.patch);
    // The frame's noise at e (the pipeline's model: floor + quadratic range^2).
    const double range_m = (e.patch.p_W - sensor_W_).norm();
    const double sigma_m = frame_.noise_floor_m + frame_.noise_quadratic_per_m * range_m * range_m;
    const double tol = Tolerance(sigma_m, range_m, e.sigma_m);
    std::size_t seen = 0, consistent = 0, above = 0;
    grid_.ForEachNear(e.g_G, footprint_m_, [&](const Eigen::Vector3f& p) {
      const Eigen::Vector3d q_S = X_WS.ToLocal(p.cast<double>());
      if (!InsideOutline(q_S.head<2>())) return;
      ++seen;
      if (std::abs(q_S.z()) <= tol) {
        ++consistent;
      } else if (q_S.z() > tol) {
        ++above;
      }
    });
    return seen >= options_.min_seen_points &&
           (above > options_.max_obstacle_points ||
            static_cast<double>(consistent) < options_.min_consistent_share * seen);
  }

  const MapperOptions& options_;
  Store& store_;
  Cells& cells_;
  const GroundFrame& ground_;
  const FrameAnalysis& frame_;
  const std::size_t k_;  // the frame's index
  const double cell_size_m_;
  const double merge_m_;
  const double cos_angle_;
  const double pose_rad_;
  const double footprint_m_;
  const Eigen::Vector3d sensor_W_;
  const Eigen::Vector2d sensor_G_;
  const internal::FrameGrid grid_;
  const std::vector<Eigen::Vector2d> outline_S_;
};

Mapper::Mapper(const Foot& foot, const MapperOptions& options)
    : foot_(foot.Clone()), options_(options), store_(std::make_unique<Store>()) {
  options_.Validate();
}

Mapper::~Mapper() = default;
Mapper::Mapper(Mapper&&) noexcept = default;
Mapper& Mapper::operator=(Mapper&&) noexcept = default;

UpEstimate MapperWorldUp(const PointCloud& cloud_S, const Pose& X_WS,
                         const MapperOptions& options) {
  ValidatePointCloud(cloud_S);
  UpEstimate up;
  if (options.pipeline.up_W.has_value()) {
    up.up_W = options.pipeline.up_W->normalized();
    up.source = UpSource::kGiven;
    up.explanation = "up given";
    return up;
  }
  // The first frame in its own sensor frame, where the camera-frame rules apply.
  up = EstimateUp(cloud_S, cloud_S.sensor_origin);
  up.up_W = (X_WS.R() * up.up_W).normalized();
  char text[96];
  std::snprintf(text, sizeof(text), "world up (%.3f, %.3f, %.3f) from the first frame, where ",
                up.up_W.x(), up.up_W.y(), up.up_W.z());
  up.explanation = text + up.explanation;
  return up;
}

FrameAnalysis AnalyzeFrame(const PointCloud& cloud_S, const Pose& X_WS, const Foot& foot,
                           const MapperOptions& options, const Eigen::Vector3d& up_W) {
  options.Validate();
  RequireValue(up_W.allFinite() && up_W.norm() > 0.0, "up_W", up_W.transpose(),
               "must be finite and nonzero");
  FrameAnalysis out;
  internal::StageClock clock;
  double cpu_s = 0.0;
  const PointCloud cloud_W = TransformCloud(cloud_S, X_WS);
  out.sensor_W = cloud_W.sensor_origin;
  out.up_W = up_W.normalized();
  clock.Stop(&out.transform_s, &cpu_s);
  PipelineOptions pipeline = options.pipeline;
  pipeline.up_W = out.up_W;
  const FootholdFinder finder(cloud_W, foot, pipeline);
  const PipelineResult result = RunPipeline(finder);
  out.footholds = result.map.patches();
  out.noise_floor_m = finder.noise_floor_m();
  out.noise_quadratic_per_m = finder.noise_quadratic_per_m();
  out.radius_m = result.radius_m;
  out.cell_size_m = result.map.cell_size_m();
  out.seeds = result.seeds.size();
  out.pipeline_timings = result.timings;
  // The points that judge map footholds: those within the region's box about the sensor.
  const GroundFrame ground(out.up_W);
  const Eigen::Vector2d sensor_G = ground.Ground(out.sensor_W);
  const Eigen::Vector2d reach = Eigen::Vector2d::Constant(options.region_radius_m);
  out.judge_points_W = internal::SampleGroundPoints(cloud_W, ground, sensor_G - reach,
                                                    sensor_G + reach, options.max_judge_points);
  return out;
}

void Mapper::set_up(const UpEstimate& up) {
  if (frames_ > 0) throw std::logic_error("Mapper::set_up: the map's up is set by its first frame");
  up_ = up;
  up_set_ = true;
}

MapUpdate Mapper::Add(const PointCloud& cloud_S, const Pose& X_WS) {
  if (frames_ == 0 && !up_set_) set_up(MapperWorldUp(cloud_S, X_WS, options_));
  return Fuse(AnalyzeFrame(cloud_S, X_WS, *foot_, options_, up_.up_W));
}

MapUpdate Mapper::Fuse(const FrameAnalysis& frame) {
  RequireValue(frame.cell_size_m > 0.0, "FrameAnalysis.cell_size_m", frame.cell_size_m,
               "must be > 0 (m)");
  if (frames_ == 0) {
    if (!up_set_) {
      up_ = UpEstimate{};
      up_.up_W = frame.up_W.normalized();
      up_.source = UpSource::kGiven;
      up_.explanation = "up given";
      up_set_ = true;
    }
    store_->ground.emplace(up_.up_W);
    radius_m_ = frame.radius_m;
    cell_size_m_ = frame.cell_size_m;
  }
  RequireValue(frame.up_W.normalized().isApprox(up_.up_W, 1e-12), "FrameAnalysis.up_W",
               frame.up_W.transpose(), "must be the map's up (the first frame's)");
  RequireValue(frame.cell_size_m == cell_size_m_ && frame.radius_m == radius_m_,
               "FrameAnalysis.cell_size_m", frame.cell_size_m,
               "must be the map's (" + internal::ToText(cell_size_m_) +
                   "): the frame was analysed with other options");
  MapUpdate update;
  update.frame = frames_;
  update.transform_s = frame.transform_s;
  update.pipeline_timings = frame.pipeline_timings;
  update.seeds = frame.seeds;
  update.footholds = frame.footholds.size();
  sensor_W_ = frame.sensor_W;
  internal::StageClock clock;
  double cpu_s = 0.0;

  Fusion fusion(*this, frame);
  std::vector<Entry> incoming;
  incoming.reserve(frame.footholds.size());
  for (const MapPatch& patch : frame.footholds) incoming.push_back(fusion.MakeEntry(patch));
  fusion.CheckPose(incoming, &update);  // against the map as it was before the frame
  for (Entry& f : incoming) fusion.Place(std::move(f), &update);  // steps 1 and 2
  fusion.Sweep(&update);                                          // steps 3 and 4
  store_->cache.reset();
  update.map_size = store_->cells.size();
  ++frames_;
  clock.Stop(&update.fusion_s, &cpu_s);
  return update;
}

const PatchMap& Mapper::map() const {
  if (frames_ == 0) throw std::logic_error("Mapper::map(): no frame added yet (no up, no ground)");
  if (!store_->cache.has_value()) {
    std::vector<const Entry*> entries;
    entries.reserve(store_->cells.size());
    for (const auto& [key, entry] : store_->cells) entries.push_back(&entry);
    std::sort(entries.begin(), entries.end(),
              [](const Entry* a, const Entry* b) { return a->order < b->order; });
    PatchMap map(up_.up_W, cell_size_m_);
    for (const Entry* e : entries) {
      MapPatch patch = e->patch;
      patch.extra["frame"] = e->frame;
      patch.extra["observations"] = e->observations;
      map.Insert(std::move(patch));
    }
    store_->cache.emplace(std::move(map));
  }
  return *store_->cache;
}

}  // namespace foothold

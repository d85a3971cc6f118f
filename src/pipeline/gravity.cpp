#include "foothold/pipeline/gravity.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "foothold/common/error.h"

namespace foothold {
namespace {

constexpr double kDegree = M_PI / 180.0;

// Whether an organized cloud is in its camera's optical frame (x right, y down, z forward, the
// camera at the origin): its pixels follow col = fx x / z + cx and row = fy y / z + cy with
// fx, fy > 0. Fitted by least squares on up to 2000 valid pixels at a regular stride; the
// frame is optical when 95% of them are within 2 px of both fits.
bool IsOpticalFrame(const PointCloud& cloud) {
  if (!cloud.IsOrganized()) return false;
  std::vector<std::size_t> sample;
  const std::size_t stride = std::max<std::size_t>(1, cloud.size() / 4000);
  for (std::size_t i = 0; i < cloud.size() && sample.size() < 2000; i += stride) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (IsValidPoint(p) && p.z() > 0.0f) sample.push_back(i);
  }
  if (sample.size() < 20) return false;
  // Fit col = a (x / z) + b and row = c (y / z) + d.
  Eigen::Matrix2d Ac = Eigen::Matrix2d::Zero(), Ar = Eigen::Matrix2d::Zero();
  Eigen::Vector2d bc = Eigen::Vector2d::Zero(), br = Eigen::Vector2d::Zero();
  for (const std::size_t i : sample) {
    const Eigen::Vector3d p = cloud.points[i].cast<double>();
    const Eigen::Vector2d gx(p.x() / p.z(), 1.0), gy(p.y() / p.z(), 1.0);
    const double col = static_cast<double>(i % cloud.width);
    const double row = static_cast<double>(i / cloud.width);
    Ac += gx * gx.transpose();
    bc += gx * col;
    Ar += gy * gy.transpose();
    br += gy * row;
  }
  const Eigen::Vector2d fc = Ac.ldlt().solve(bc), fr = Ar.ldlt().solve(br);
  if (!(fc(0) > 0.0) || !(fr(0) > 0.0)) return false;
  std::size_t good = 0;
  for (const std::size_t i : sample) {
    const Eigen::Vector3d p = cloud.points[i].cast<double>();
    const double col = static_cast<double>(i % cloud.width);
    const double row = static_cast<double>(i / cloud.width);
    good += std::abs(fc(0) * p.x() / p.z() + fc(1) - col) <= 2.0 &&
            std::abs(fr(0) * p.y() / p.z() + fr(1) - row) <= 2.0;
  }
  return good >= 0.95 * static_cast<double>(sample.size());
}

// Rule 1: the VIEWPOINT orientation is neither the identity nor PCL's legacy camera-frame mark,
// (w, x, y, z) = (0, 1, 0, 0): a half turn about x that PCL's OpenNI grabbers wrote into
// camera-frame clouds (the shared region_growing_rgb_tutorial.pcd and
// table_scene_mug_stereo_textured.pcd carry it; their points are in the camera's optical frame).
bool IsRegistered(const PointCloud& cloud) {
  if (!cloud.has_viewpoint) return false;
  const Eigen::Matrix3d R = cloud.sensor_orientation.normalized().toRotationMatrix();
  const Eigen::Matrix3d legacy = Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  return !R.isIdentity(1e-9) && !R.isApprox(legacy, 1e-9);
}

// How plausible u is as up, in [0, 1] (see the file comment).
double Plausibility(const Eigen::Vector3d& u, bool camera_frame, const UpEstimateOptions& o) {
  if (camera_frame) {
    if (std::abs(u.x()) > std::sin(40.0 * kDegree)) return 0.0;
    return -u.y() >= 0.0 ? 1.0 : 0.0;
  }
  return u.z() >= std::cos(o.max_tilt_from_z_deg * kDegree) ? 1.0 : 0.0;
}

std::string Describe(const Eigen::Vector3d& up, const char* how) {
  char text[256];
  std::snprintf(text, sizeof(text), "up (%.3f, %.3f, %.3f): %s", up.x(), up.y(), up.z(), how);
  return text;
}

}  // namespace

std::string_view ToString(UpSource source) {
  switch (source) {
    case UpSource::kGiven:
      return "given";
    case UpSource::kViewpoint:
      return "viewpoint";
    case UpSource::kSurfaces:
      return "surfaces";
    case UpSource::kDefault:
      return "default";
  }
  return "unknown";
}

void UpEstimateOptions::Validate() const {
  const std::string p = "UpEstimateOptions.";
  RequireValue(cell_size_m > 0.0 && std::isfinite(cell_size_m), p + "cell_size_m", cell_size_m,
               "must be finite and > 0 (m)");
  RequireValue(flatness > 0.0 && flatness <= 1.0, p + "flatness", flatness, "must be in (0, 1]");
  RequireValue(cluster_angle_deg > 0.0 && cluster_angle_deg < 90.0, p + "cluster_angle_deg",
               cluster_angle_deg, "must be in (0, 90) (degrees)");
  RequireValue(max_tilt_from_z_deg > 0.0 && max_tilt_from_z_deg <= 180.0, p + "max_tilt_from_z_deg",
               max_tilt_from_z_deg, "must be in (0, 180] (degrees)");
  RequireValue(min_area_m2 >= 0.0, p + "min_area_m2", min_area_m2, "must be >= 0 (m^2)");
  RequireValue(max_points >= 1, p + "max_points", max_points, "must be >= 1");
}

UpEstimate EstimateUp(const PointCloud& cloud, const Eigen::Vector3d& viewpoint_W,
                      const UpEstimateOptions& options) {
  options.Validate();
  UpEstimate out;
  if (IsRegistered(cloud)) {
    out.source = UpSource::kViewpoint;
    out.explanation = Describe(out.up_W,
                               "the cloud's VIEWPOINT orientation is not the identity, so it is "
                               "registered in a world frame, taken as z up (ROS REP 103)");
    return out;
  }
  out.camera_frame = IsOpticalFrame(cloud);
  SurfaceCellOptions cell_options;
  cell_options.cell_size_m = options.cell_size_m;
  cell_options.max_points = options.max_points;
  cell_options.viewpoint_W = viewpoint_W;
  std::vector<SurfaceCell> flat;
  for (const SurfaceCell& c : ComputeSurfaceCells(cloud, cell_options).cells) {
    if (c.spread_m.x() <= options.flatness * c.spread_m.y()) flat.push_back(c);
  }
  for (const SurfaceCell& c : flat) out.flat_area_m2 += c.area_m2();
  // Mean shift from every plausible flat cell's normal would be quadratic in the cells; the
  // normals are first pooled into bins of a cube map (24 x 24 a face, ~4 degrees), each bin's
  // area-weighted mean normal a candidate.
  constexpr int kBins = 24;
  std::vector<Eigen::Vector3d> bin_sum(6 * kBins * kBins, Eigen::Vector3d::Zero());
  std::vector<double> bin_area(bin_sum.size(), 0.0);
  for (const SurfaceCell& c : flat) {
    const Eigen::Vector3d& n = c.normal_W;
    int axis;
    const double m = n.cwiseAbs().maxCoeff(&axis);
    const int face = 2 * axis + (n(axis) < 0.0);
    const double s = n((axis + 1) % 3) / m, t = n((axis + 2) % 3) / m;
    const int i = std::min(kBins - 1, static_cast<int>((s + 1.0) * 0.5 * kBins));
    const int j = std::min(kBins - 1, static_cast<int>((t + 1.0) * 0.5 * kBins));
    const std::size_t b = static_cast<std::size_t>((face * kBins + i) * kBins + j);
    bin_sum[b] += c.area_m2() * n;
    bin_area[b] += c.area_m2();
  }
  const double cos_cluster = std::cos(options.cluster_angle_deg * kDegree);
  // The group about u: the flat cells within the cluster angle, and their mean normal.
  const auto group = [&](const Eigen::Vector3d& u, Eigen::Vector3d* mean) {
    Eigen::Vector3d sum = Eigen::Vector3d::Zero();
    double area = 0.0;
    for (const SurfaceCell& c : flat) {
      if (c.normal_W.dot(u) < cos_cluster) continue;
      sum += c.area_m2() * c.normal_W;
      area += c.area_m2();
    }
    *mean = sum.norm() > 0.0 ? Eigen::Vector3d(sum.normalized()) : u;
    return area;
  };
  double best_area = 0.0;
  Eigen::Vector3d best = Eigen::Vector3d::UnitZ();
  std::vector<std::size_t> used;
  std::vector<Eigen::Vector3d> bin_direction(bin_sum.size(), Eigen::Vector3d::Zero());
  for (std::size_t b = 0; b < bin_sum.size(); ++b) {
    if (!(bin_area[b] > 0.0) || !(bin_sum[b].norm() > 0.0)) continue;
    used.push_back(b);
    bin_direction[b] = bin_sum[b].normalized();
  }
  // The plausible directions first; a cloud in none of the conventions (say a frame levelled
  // with x down) gets its largest group of any direction.
  bool plausible = true;
  for (const bool restrict : {true, false}) {
    for (const std::size_t b : used) {
      const Eigen::Vector3d& u = bin_direction[b];
      if (restrict && Plausibility(u, out.camera_frame, options) <= 0.0) continue;
      double area = 0.0;
      for (const std::size_t o : used) {
        if (bin_direction[o].dot(u) >= cos_cluster) area += bin_area[o];
      }
      if (area > best_area) {
        best_area = area;
        best = u;
      }
    }
    if (best_area > options.min_area_m2) break;
    plausible = false;
  }
  if (best_area <= options.min_area_m2) {
    out.source = UpSource::kDefault;
    out.explanation = Describe(out.up_W,
                               "no flat surfaces were found, so the cloud "
                               "frame's +z");
    return out;
  }
  // Two mean-shift steps refine the winner on the cells themselves.
  Eigen::Vector3d mean = best;
  for (int step = 0; step < 2; ++step) out.group_area_m2 = group(Eigen::Vector3d(mean), &mean);
  out.up_W = mean;
  out.source = UpSource::kSurfaces;
  char how[256];
  std::snprintf(how, sizeof(how),
                "the mean normal of the largest group of flat surfaces facing the sensor "
                "(%.2f of %.2f m^2 of flat surface; %s)",
                out.group_area_m2, out.flat_area_m2,
                !plausible         ? "no such group lies near the frame's conventional up"
                : out.camera_frame ? "a camera-frame cloud: up near image up"
                                   : "up near +z");
  out.explanation = Describe(out.up_W, how);
  return out;
}

}  // namespace foothold

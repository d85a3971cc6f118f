// libFuzzer target: the pipeline's YAML config reader (pipeline/config.h) on arbitrary text. It
// must read it or throw foothold::ParseError whose message starts with the source name. What it
// reads must pass PipelineOptions::Validate and name a foot that ParseFoot accepts; the same text
// applied on top of what it read must read the same (the keys set values, never accumulate); and
// the options written back as a config holding every key (FormatConfig below, with the key names
// of config/default.yaml) must read back bit for bit.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <yaml-cpp/yaml.h>
#include <Eigen/Core>

#include "foothold/common/error.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/fitting/robust_loss.h"
#include "foothold/patch/boundary.h"
#include "foothold/pipeline/config.h"
#include "foothold/pipeline/pipeline_options.h"
#include "fuzz_input.h"

namespace {

using foothold::fuzz::Check;

constexpr std::string_view kSource = "fuzz.yaml";

// ---- Writing options as a config ----

std::string Number(double v) {
  if (std::isnan(v)) return ".nan";
  if (std::isinf(v)) return v > 0 ? ".inf" : "-.inf";
  return foothold::internal::ToText(v);
}

std::string Vector(const Eigen::Vector3d& v) {
  return "[" + Number(v.x()) + ", " + Number(v.y()) + ", " + Number(v.z()) + "]";
}

std::string OptionalVector(const std::optional<Eigen::Vector3d>& v) {
  return v ? Vector(*v) : "null";
}

std::string OptionalNumber(const std::optional<double>& v) { return v ? Number(*v) : "null"; }

std::string Bool(bool b) { return b ? "true" : "false"; }

std::string Quoted(const std::string& s) {
  YAML::Emitter out;
  out << YAML::DoubleQuoted << s;
  Check(out.good());
  return out.c_str();
}

std::string FormatConfig(const foothold::PipelineConfig& config) {
  const foothold::PipelineOptions& o = config.options;
  const foothold::FitOptions& f = o.fit;
  std::string seeds = "[";
  for (std::size_t i = 0; i < o.seed_points_W.size(); ++i) {
    seeds += (i > 0 ? ", " : "") + Vector(o.seed_points_W[i]);
  }
  seeds += "]";
  std::string y;
  if (config.foot) y += "foot: " + Quoted(*config.foot) + "\n";
  y += "seed_points_m: " + seeds + "\n";
  y += "seed_count: " + std::to_string(o.seed_count) + "\n";
  y += "seed_method: " + std::string(foothold::ToString(o.seed_method)) + "\n";
  y += "spread_candidates: " + std::to_string(o.spread_candidates) + "\n";
  y += "salient_normal_radius_m: " + Number(o.salient_normal_radius_m) + "\n";
  y += "random_seed: " + std::to_string(o.random_seed) + "\n";
  y += "radius_m: " + Number(o.radius_m) + "\n";
  y += "viewpoint_m: " + OptionalVector(o.viewpoint_W) + "\n";
  y += "fit:\n";
  y += "  surface: " + std::string(foothold::ToString(f.surface)) + "\n";
  y += "  curvature_tolerance_per_m: " + Number(f.curvature_tolerance) + "\n";
  y += "  curvature_significance: " + Number(f.curvature_significance) + "\n";
  y += "  constrain_apex: " + Bool(f.constrain_apex) + "\n";
  y += "  non_paraboloid_factor: " + Number(f.non_paraboloid_factor) + "\n";
  y += "  robust_loss: " + std::string(foothold::ToString(f.robust_loss)) + "\n";
  y += "  robust_scale_m: " + Number(f.robust_scale_m) + "\n";
  y += "  max_points: " + std::to_string(f.max_points) + "\n";
  y += "  drop_non_finite: " + Bool(f.drop_non_finite) + "\n";
  y += "  coincident_tolerance_m: " + Number(f.coincident_tolerance_m) + "\n";
  y += "  collinear_tolerance: " + Number(f.collinear_tolerance) + "\n";
  y += "  max_iterations: " + std::to_string(f.max_iterations) + "\n";
  y += "  function_tolerance: " + Number(f.function_tolerance) + "\n";
  y += "  parameter_tolerance: " + Number(f.parameter_tolerance) + "\n";
  y += "  gradient_tolerance: " + Number(f.gradient_tolerance) + "\n";
  y += "  plane_boundary: " + std::string(foothold::ToString(f.plane_boundary)) + "\n";
  y += "  boundary_coverage_probability: " + Number(f.boundary_coverage_probability) + "\n";
  y += "  min_points: " + std::to_string(f.min_points) + "\n";
  y += "  min_curvature_per_m: " + Number(f.min_curvature) + "\n";
  y += "  max_curvature_per_m: " + Number(f.max_curvature) + "\n";
  y += "  max_curvature_extent: " + Number(f.max_curvature_extent) + "\n";
  y += "  max_residual_m: " + Number(f.max_residual_m) + "\n";
  y += "  min_coverage: " + Number(f.min_coverage) + "\n";
  y += "  coverage:\n";
  y += "    cell_size_m: " + Number(f.coverage.cell_size_m) + "\n";
  y += "    target_cells: " + std::to_string(f.coverage.target_cells) + "\n";
  y += "    inside_threshold: " + Number(f.coverage.inside_threshold) + "\n";
  y += "    outside_threshold: " + Number(f.coverage.outside_threshold) + "\n";
  y += "up: " + OptionalVector(o.up_W) + "\n";
  y += "max_slope_deg: " + Number(o.max_slope_deg) + "\n";
  y += "heading: " + OptionalVector(o.heading_W) + "\n";
  y += "contact_tolerance_m: " + Number(o.contact_tolerance_m) + "\n";
  y += "residual_threshold_m: " + Number(o.residual_threshold_m) + "\n";
  y += "residual_reach_m: " + Number(o.residual_reach_m) + "\n";
  y += "noise_floor_m: " + OptionalNumber(o.noise_floor_m) + "\n";
  y += "noise_quadratic_per_m: " + OptionalNumber(o.noise_quadratic_per_m) + "\n";
  y += "residual_sigmas: " + Number(o.residual_sigmas) + "\n";
  y += "risk_sigmas: " + Number(o.risk_sigmas) + "\n";
  y += "footprint_cell_m: " + Number(o.footprint_cell_m) + "\n";
  y += "min_support_share: " + Number(o.min_support_share) + "\n";
  y += "support_sigmas: " + Number(o.support_sigmas) + "\n";
  y += "bump_sigmas: " + Number(o.bump_sigmas) + "\n";
  y += "max_bump_points: " + std::to_string(o.max_bump_points) + "\n";
  y += "stable_residual_sigmas: " + Number(o.stable_residual_sigmas) + "\n";
  y += "score:\n";
  y += "  positive_residual_scale_m: " + Number(o.score.positive_residual_scale_m) + "\n";
  y += "  margin_scale_m: " + Number(o.score.margin_scale_m) + "\n";
  y += "  unstable_factor: " + Number(o.score.unstable_factor) + "\n";
  y += "cell_size_m: " + Number(o.cell_size_m) + "\n";
  y += "threads: " + std::to_string(o.threads) + "\n";
  return y;
}

// ---- Comparing options bit for bit ----

bool Same(double a, double b) {
  return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b) ||
         (std::isnan(a) && std::isnan(b));
}

bool Same(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  return Same(a.x(), b.x()) && Same(a.y(), b.y()) && Same(a.z(), b.z());
}

bool Same(const std::optional<Eigen::Vector3d>& a, const std::optional<Eigen::Vector3d>& b) {
  return a.has_value() == b.has_value() && (!a || Same(*a, *b));
}

bool Same(const std::optional<double>& a, const std::optional<double>& b) {
  return a.has_value() == b.has_value() && (!a || Same(*a, *b));
}

bool Same(const foothold::FitOptions& a, const foothold::FitOptions& b) {
  return a.surface == b.surface && Same(a.curvature_tolerance, b.curvature_tolerance) &&
         Same(a.curvature_significance, b.curvature_significance) &&
         a.constrain_apex == b.constrain_apex &&
         Same(a.non_paraboloid_factor, b.non_paraboloid_factor) &&
         Same(a.viewpoint_W, b.viewpoint_W) && a.robust_loss == b.robust_loss &&
         Same(a.robust_scale_m, b.robust_scale_m) && a.max_points == b.max_points &&
         a.drop_non_finite == b.drop_non_finite &&
         Same(a.coincident_tolerance_m, b.coincident_tolerance_m) &&
         Same(a.collinear_tolerance, b.collinear_tolerance) &&
         a.max_iterations == b.max_iterations && Same(a.function_tolerance, b.function_tolerance) &&
         Same(a.parameter_tolerance, b.parameter_tolerance) &&
         Same(a.gradient_tolerance, b.gradient_tolerance) && a.plane_boundary == b.plane_boundary &&
         Same(a.boundary_coverage_probability, b.boundary_coverage_probability) &&
         a.min_points == b.min_points && Same(a.min_curvature, b.min_curvature) &&
         Same(a.max_curvature, b.max_curvature) &&
         Same(a.max_curvature_extent, b.max_curvature_extent) &&
         Same(a.max_residual_m, b.max_residual_m) && Same(a.min_coverage, b.min_coverage) &&
         Same(a.coverage.cell_size_m, b.coverage.cell_size_m) &&
         a.coverage.target_cells == b.coverage.target_cells &&
         Same(a.coverage.inside_threshold, b.coverage.inside_threshold) &&
         Same(a.coverage.outside_threshold, b.coverage.outside_threshold);
}

bool Same(const foothold::PipelineConfig& a, const foothold::PipelineConfig& b) {
  const foothold::PipelineOptions& x = a.options;
  const foothold::PipelineOptions& y = b.options;
  if (a.foot != b.foot || x.seed_points_W.size() != y.seed_points_W.size()) return false;
  for (std::size_t i = 0; i < x.seed_points_W.size(); ++i) {
    if (!Same(x.seed_points_W[i], y.seed_points_W[i])) return false;
  }
  return x.seed_count == y.seed_count && x.seed_method == y.seed_method &&
         x.spread_candidates == y.spread_candidates &&
         Same(x.salient_normal_radius_m, y.salient_normal_radius_m) &&
         x.random_seed == y.random_seed && Same(x.radius_m, y.radius_m) && Same(x.fit, y.fit) &&
         Same(x.viewpoint_W, y.viewpoint_W) && Same(x.up_W, y.up_W) &&
         Same(x.max_slope_deg, y.max_slope_deg) && Same(x.heading_W, y.heading_W) &&
         Same(x.contact_tolerance_m, y.contact_tolerance_m) &&
         Same(x.residual_threshold_m, y.residual_threshold_m) &&
         Same(x.residual_reach_m, y.residual_reach_m) && Same(x.noise_floor_m, y.noise_floor_m) &&
         Same(x.noise_quadratic_per_m, y.noise_quadratic_per_m) &&
         Same(x.residual_sigmas, y.residual_sigmas) && Same(x.risk_sigmas, y.risk_sigmas) &&
         Same(x.footprint_cell_m, y.footprint_cell_m) &&
         Same(x.min_support_share, y.min_support_share) &&
         Same(x.support_sigmas, y.support_sigmas) && Same(x.bump_sigmas, y.bump_sigmas) &&
         x.max_bump_points == y.max_bump_points &&
         Same(x.stable_residual_sigmas, y.stable_residual_sigmas) &&
         Same(x.score.positive_residual_scale_m, y.score.positive_residual_scale_m) &&
         Same(x.score.margin_scale_m, y.score.margin_scale_m) &&
         Same(x.score.unstable_factor, y.score.unstable_factor) &&
         Same(x.cell_size_m, y.cell_size_m) && x.threads == y.threads;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  foothold::PipelineConfig config;
  try {
    config = foothold::ParsePipelineConfig(text, kSource);
  } catch (const foothold::ParseError& e) {
    const std::string_view message = e.what();
    Check(message.starts_with(std::string(kSource) + ":"));
    return 0;
  }
  config.options.Validate();
  Check(!config.foot || foothold::ParseFoot(*config.foot) != nullptr);

  Check(Same(foothold::ParsePipelineConfig(text, kSource, config.options), config));

  const std::string formatted = FormatConfig(config);
  Check(Same(foothold::ParsePipelineConfig(formatted, "fuzz-round-trip.yaml"), config));
  return 0;
}

#include "foothold/pipeline/config.h"

#include <cmath>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "common/yaml_reader.h"
#include "foothold/common/error.h"
#include "foothold/contact/foot_factory.h"
#include "io/file_bytes.h"

namespace foothold {
namespace {

void ReadFit(const internal::YamlReader& r, const YAML::Node& node, FitOptions* f) {
  CoverageOptions* c = &f->coverage;
  r.Section(
      node, "fit",
      {{"surface",
        [&](const YAML::Node& n, const std::string& k) {
          const std::string s = r.String(n, k);
          f->surface = r.Checked(n, k, [&] { return SurfaceChoiceFromString(s, k); });
        }},
       {"curvature_tolerance_per_m",
        [&](const YAML::Node& n, const std::string& k) {
          f->curvature_tolerance = r.Number(n, k);
        }},
       {"curvature_significance",
        [&](const YAML::Node& n, const std::string& k) {
          f->curvature_significance = r.Number(n, k);
        }},
       {"constrain_apex",
        [&](const YAML::Node& n, const std::string& k) { f->constrain_apex = r.Bool(n, k); }},
       {"non_paraboloid_factor",
        [&](const YAML::Node& n, const std::string& k) {
          f->non_paraboloid_factor = r.Number(n, k);
        }},
       {"robust_loss",
        [&](const YAML::Node& n, const std::string& k) {
          const std::string s = r.String(n, k);
          f->robust_loss = r.Checked(n, k, [&] { return RobustLossFromString(s, k); });
        }},
       {"robust_scale_m",
        [&](const YAML::Node& n, const std::string& k) { f->robust_scale_m = r.Number(n, k); }},
       {"max_points",
        [&](const YAML::Node& n, const std::string& k) { f->max_points = r.Integer<int>(n, k); }},
       {"drop_non_finite",
        [&](const YAML::Node& n, const std::string& k) { f->drop_non_finite = r.Bool(n, k); }},
       {"coincident_tolerance_m",
        [&](const YAML::Node& n, const std::string& k) {
          f->coincident_tolerance_m = r.Number(n, k);
        }},
       {"collinear_tolerance",
        [&](const YAML::Node& n, const std::string& k) {
          f->collinear_tolerance = r.Number(n, k);
        }},
       {"max_iterations", [&](const YAML::Node& n,
                              const std::string& k) { f->max_iterations = r.Integer<int>(n, k); }},
       {"function_tolerance",
        [&](const YAML::Node& n, const std::string& k) { f->function_tolerance = r.Number(n, k); }},
       {"parameter_tolerance",
        [&](const YAML::Node& n, const std::string& k) {
          f->parameter_tolerance = r.Number(n, k);
        }},
       {"gradient_tolerance",
        [&](const YAML::Node& n, const std::string& k) { f->gradient_tolerance = r.Number(n, k); }},
       {"plane_boundary",
        [&](const YAML::Node& n, const std::string& k) {
          const std::string s = r.String(n, k);
          f->plane_boundary = r.Checked(n, k, [&] { return BoundaryTypeFromString(s, k); });
        }},
       {"boundary_coverage_probability",
        [&](const YAML::Node& n, const std::string& k) {
          f->boundary_coverage_probability = r.Number(n, k);
        }},
       {"min_points",
        [&](const YAML::Node& n, const std::string& k) { f->min_points = r.Integer<int>(n, k); }},
       {"min_curvature_per_m",
        [&](const YAML::Node& n, const std::string& k) { f->min_curvature = r.Number(n, k); }},
       {"max_curvature_per_m",
        [&](const YAML::Node& n, const std::string& k) { f->max_curvature = r.Number(n, k); }},
       {"max_curvature_extent",
        [&](const YAML::Node& n, const std::string& k) {
          f->max_curvature_extent = r.Number(n, k);
        }},
       {"max_residual_m",
        [&](const YAML::Node& n, const std::string& k) { f->max_residual_m = r.Number(n, k); }},
       {"min_coverage",
        [&](const YAML::Node& n, const std::string& k) { f->min_coverage = r.Number(n, k); }},
       {"coverage", [&](const YAML::Node& node_c, const std::string& kc) {
          r.Section(
              node_c, kc,
              {{"cell_size_m", [&](const YAML::Node& n,
                                   const std::string& k) { c->cell_size_m = r.Number(n, k); }},
               {"target_cells",
                [&](const YAML::Node& n, const std::string& k) {
                  c->target_cells = r.Integer<int>(n, k);
                }},
               {"inside_threshold",
                [&](const YAML::Node& n, const std::string& k) {
                  c->inside_threshold = r.Number(n, k);
                }},
               {"outside_threshold", [&](const YAML::Node& n, const std::string& k) {
                  c->outside_threshold = r.Number(n, k);
                }}});
        }}});
}

void ReadScore(const internal::YamlReader& r, const YAML::Node& node, ScoreOptions* s) {
  r.Section(node, "score",
            {{"positive_residual_scale_m",
              [&](const YAML::Node& n, const std::string& k) {
                s->positive_residual_scale_m = r.Number(n, k);
              }},
             {"margin_scale_m", [&](const YAML::Node& n,
                                    const std::string& k) { s->margin_scale_m = r.Number(n, k); }},
             {"unstable_factor", [&](const YAML::Node& n, const std::string& k) {
                s->unstable_factor = r.Number(n, k);
              }}});
}

}  // namespace

PipelineConfig ParsePipelineConfig(std::string_view text, std::string_view source,
                                   const PipelineOptions& base) {
  const internal::YamlReader r(source);
  const YAML::Node root = r.Load(text);
  PipelineConfig config{std::nullopt, base};
  PipelineOptions& o = config.options;
  r.Section(
      root, "",
      {{"foot",
        [&](const YAML::Node& n, const std::string& k) {
          const std::string s = r.String(n, k);
          r.Checked(n, k, [&] { return ParseFoot(s); });
          config.foot = s;
        }},
       {"seed_points_m",
        [&](const YAML::Node& n, const std::string& k) {
          if (!n.IsNull() && !n.IsSequence()) r.Fail(n, k, "must be a list of [x, y, z] points");
          o.seed_points_W.clear();
          for (std::size_t i = 0; n.IsSequence() && i < n.size(); ++i) {
            o.seed_points_W.push_back(r.Vector(n[i], k + "[" + std::to_string(i) + "]"));
          }
        }},
       {"seed_count", [&](const YAML::Node& n,
                          const std::string& k) { o.seed_count = r.Integer<std::size_t>(n, k); }},
       {"seed_method",
        [&](const YAML::Node& n, const std::string& k) {
          const std::string s = r.String(n, k);
          o.seed_method = r.Checked(n, k, [&] { return SeedMethodFromString(s, k); });
        }},
       {"spread_candidates",
        [&](const YAML::Node& n, const std::string& k) {
          o.spread_candidates = r.Integer<std::size_t>(n, k);
        }},
       {"salient_normal_radius_m",
        [&](const YAML::Node& n, const std::string& k) {
          o.salient_normal_radius_m = r.Number(n, k);
        }},
       {"random_seed",
        [&](const YAML::Node& n, const std::string& k) {
          o.random_seed = r.Integer<std::uint64_t>(n, k);
        }},
       {"radius_m",
        [&](const YAML::Node& n, const std::string& k) { o.radius_m = r.Number(n, k); }},
       {"neighborhood_sample",
        [&](const YAML::Node& n, const std::string& k) {
          const std::string s = r.String(n, k);
          o.neighborhood_sample =
              r.Checked(n, k, [&] { return NeighborhoodSampleFromString(s, k); });
        }},
       {"fit", [&](const YAML::Node& n, const std::string&) { ReadFit(r, n, &o.fit); }},
       {"viewpoint_m",
        [&](const YAML::Node& n, const std::string& k) { o.viewpoint_W = r.OptionalVector(n, k); }},
       {"up",
        [&](const YAML::Node& n, const std::string& k) {
          o.up_W = n.IsScalar() && n.Scalar() == "auto" ? std::nullopt : r.OptionalVector(n, k);
        }},
       {"max_slope_deg",
        [&](const YAML::Node& n, const std::string& k) { o.max_slope_deg = r.Number(n, k); }},
       {"heading",
        [&](const YAML::Node& n, const std::string& k) { o.heading_W = r.OptionalVector(n, k); }},
       {"contact_tolerance_m",
        [&](const YAML::Node& n, const std::string& k) { o.contact_tolerance_m = r.Number(n, k); }},
       {"residual_threshold_m",
        [&](const YAML::Node& n, const std::string& k) {
          o.residual_threshold_m = r.Number(n, k);
        }},
       {"residual_reach_m",
        [&](const YAML::Node& n, const std::string& k) { o.residual_reach_m = r.Number(n, k); }},
       {"noise_floor_m", [&](const YAML::Node& n,
                             const std::string& k) { o.noise_floor_m = r.OptionalNumber(n, k); }},
       {"noise_quadratic_per_m",
        [&](const YAML::Node& n, const std::string& k) {
          o.noise_quadratic_per_m = r.OptionalNumber(n, k);
        }},
       {"residual_sigmas",
        [&](const YAML::Node& n, const std::string& k) { o.residual_sigmas = r.Number(n, k); }},
       {"risk_sigmas",
        [&](const YAML::Node& n, const std::string& k) { o.risk_sigmas = r.Number(n, k); }},
       {"footprint_cell_m",
        [&](const YAML::Node& n, const std::string& k) { o.footprint_cell_m = r.Number(n, k); }},
       {"min_support_share",
        [&](const YAML::Node& n, const std::string& k) { o.min_support_share = r.Number(n, k); }},
       {"support_sigmas",
        [&](const YAML::Node& n, const std::string& k) { o.support_sigmas = r.Number(n, k); }},
       {"bump_sigmas",
        [&](const YAML::Node& n, const std::string& k) { o.bump_sigmas = r.Number(n, k); }},
       {"stable_residual_sigmas",
        [&](const YAML::Node& n, const std::string& k) {
          o.stable_residual_sigmas = r.Number(n, k);
        }},
       {"max_bump_points",
        [&](const YAML::Node& n, const std::string& k) {
          o.max_bump_points = r.Integer<std::size_t>(n, k);
        }},
       {"score", [&](const YAML::Node& n, const std::string&) { ReadScore(r, n, &o.score); }},
       {"cell_size_m",
        [&](const YAML::Node& n, const std::string& k) { o.cell_size_m = r.Number(n, k); }},
       {"threads",
        [&](const YAML::Node& n, const std::string& k) { o.threads = r.Integer<int>(n, k); }}});
  try {
    o.Validate();
  } catch (const std::invalid_argument& e) {
    throw ParseError(std::string(source) + ": " + e.what());
  }
  return config;
}

PipelineConfig ReadPipelineConfig(const std::filesystem::path& path, const PipelineOptions& base) {
  return ParsePipelineConfig(internal::ReadFileText(path), path.string(), base);
}

}  // namespace foothold

// The YAML config (config.h): config/default.yaml is every default, keys override, and unknown
// keys, wrong types and bad values are errors naming the file, line and key.
#include "foothold/pipeline/config.h"

#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "support/test_data.h"

namespace foothold {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParsePipelineConfig(text, "test.yaml");
  } catch (const ParseError& e) {
    return e.what();
  }
  return "";
}

void ExpectSameFit(const FitOptions& a, const FitOptions& b) {
  EXPECT_EQ(a.surface, b.surface);
  EXPECT_EQ(a.curvature_tolerance, b.curvature_tolerance);
  EXPECT_EQ(a.curvature_significance, b.curvature_significance);
  EXPECT_EQ(a.constrain_apex, b.constrain_apex);
  EXPECT_EQ(a.non_paraboloid_factor, b.non_paraboloid_factor);
  EXPECT_EQ(a.robust_loss, b.robust_loss);
  EXPECT_EQ(a.robust_scale_m, b.robust_scale_m);
  EXPECT_EQ(a.max_points, b.max_points);
  EXPECT_EQ(a.drop_non_finite, b.drop_non_finite);
  EXPECT_EQ(a.coincident_tolerance_m, b.coincident_tolerance_m);
  EXPECT_EQ(a.collinear_tolerance, b.collinear_tolerance);
  EXPECT_EQ(a.max_iterations, b.max_iterations);
  EXPECT_EQ(a.function_tolerance, b.function_tolerance);
  EXPECT_EQ(a.parameter_tolerance, b.parameter_tolerance);
  EXPECT_EQ(a.gradient_tolerance, b.gradient_tolerance);
  EXPECT_EQ(a.plane_boundary, b.plane_boundary);
  EXPECT_EQ(a.boundary_coverage_probability, b.boundary_coverage_probability);
  EXPECT_EQ(a.min_points, b.min_points);
  EXPECT_EQ(a.min_curvature, b.min_curvature);
  EXPECT_EQ(a.max_curvature, b.max_curvature);
  EXPECT_EQ(a.max_curvature_extent, b.max_curvature_extent);
  EXPECT_EQ(a.max_residual_m, b.max_residual_m);
  EXPECT_EQ(a.min_coverage, b.min_coverage);
  EXPECT_EQ(a.coverage.cell_size_m, b.coverage.cell_size_m);
  EXPECT_EQ(a.coverage.target_cells, b.coverage.target_cells);
  EXPECT_EQ(a.coverage.inside_threshold, b.coverage.inside_threshold);
  EXPECT_EQ(a.coverage.outside_threshold, b.coverage.outside_threshold);
}

TEST(PipelineConfig, DefaultFileHoldsEveryDefault) {
  // Start from options that differ everywhere, so that every key of the file must be read.
  PipelineOptions base;
  base.seed_points_W = {{1, 2, 3}};
  base.seed_count = 7;
  base.seed_method = SeedMethod::kSalient;
  base.spread_candidates = 3;
  base.salient_normal_radius_m = 0.5;
  base.random_seed = 9;
  base.radius_m = 0.3;
  base.viewpoint_W = Eigen::Vector3d(1, 1, 1);
  base.up_W = {0, -1, 0};
  base.max_slope_deg = 10;
  base.heading_W = Eigen::Vector3d(1, 0, 0);
  base.contact_tolerance_m = 1e-3;
  base.residual_threshold_m = 0.1;
  base.residual_reach_m = 0.5;
  base.score.positive_residual_scale_m = 1;
  base.score.margin_scale_m = 1;
  base.score.unstable_factor = 1;
  base.cell_size_m = 0.5;
  base.fit.surface = SurfaceChoice::kPlane;
  base.fit.curvature_tolerance = 1;
  base.fit.curvature_significance = 1;
  base.fit.constrain_apex = false;
  base.fit.non_paraboloid_factor = 0.5;
  base.fit.robust_loss = RobustLoss::kHuber;
  base.fit.robust_scale_m = 1;
  base.fit.max_points = 5;
  base.fit.drop_non_finite = false;
  base.fit.coincident_tolerance_m = 1;
  base.fit.collinear_tolerance = 0.5;
  base.fit.max_iterations = 5;
  base.fit.function_tolerance = 1;
  base.fit.parameter_tolerance = 1;
  base.fit.gradient_tolerance = 1;
  base.fit.plane_boundary = BoundaryType::kQuad;
  base.fit.boundary_coverage_probability = 0.5;
  base.fit.min_points = 50;
  base.fit.min_curvature = -1;
  base.fit.max_curvature = 1;
  base.fit.max_curvature_extent = 1;
  base.fit.max_residual_m = 1;
  base.fit.min_coverage = 0.1;
  base.fit.coverage.cell_size_m = 1;
  base.fit.coverage.target_cells = 5;
  base.fit.coverage.inside_threshold = 1;
  base.fit.coverage.outside_threshold = 1;
  base.threads = 3;
  const PipelineConfig config =
      ReadPipelineConfig(test::SourceDir() / "config" / "default.yaml", base);
  const PipelineOptions d;
  const PipelineOptions& o = config.options;
  EXPECT_EQ(config.foot, "rect:0.20x0.10");
  EXPECT_EQ(o.seed_points_W.size(), 0u);
  EXPECT_EQ(o.seed_count, d.seed_count);
  EXPECT_EQ(o.seed_method, d.seed_method);
  EXPECT_EQ(o.spread_candidates, d.spread_candidates);
  EXPECT_EQ(o.salient_normal_radius_m, d.salient_normal_radius_m);
  EXPECT_EQ(o.random_seed, d.random_seed);
  EXPECT_EQ(o.radius_m, d.radius_m);
  EXPECT_EQ(o.neighborhood_sample, d.neighborhood_sample);
  EXPECT_EQ(o.viewpoint_W, d.viewpoint_W);
  EXPECT_EQ(o.up_W, d.up_W);
  EXPECT_EQ(o.max_slope_deg, d.max_slope_deg);
  EXPECT_EQ(o.heading_W, d.heading_W);
  EXPECT_EQ(o.contact_tolerance_m, d.contact_tolerance_m);
  EXPECT_EQ(o.residual_threshold_m, d.residual_threshold_m);
  EXPECT_EQ(o.residual_reach_m, d.residual_reach_m);
  EXPECT_EQ(o.score.positive_residual_scale_m, d.score.positive_residual_scale_m);
  EXPECT_EQ(o.score.margin_scale_m, d.score.margin_scale_m);
  EXPECT_EQ(o.score.unstable_factor, d.score.unstable_factor);
  EXPECT_EQ(o.cell_size_m, d.cell_size_m);
  ExpectSameFit(o.fit, d.fit);
  EXPECT_EQ(o.threads, 3);  // commented out in the file: the caller's value stays
}

TEST(PipelineConfig, KeysOverrideAndOthersStay) {
  const PipelineConfig c = ParsePipelineConfig(
      "seed_count: 120\nup: [0, -1, 0]\nheading: [1, 0, 0]\nfit:\n  max_points: 0\n"
      "  surface: plane\nseed_points_m: [[1, 2, 3], [4, 5, 6]]\nthreads: 2\n",
      "test.yaml");
  EXPECT_EQ(c.options.seed_count, 120u);
  EXPECT_EQ(c.options.up_W, Eigen::Vector3d(0, -1, 0));
  EXPECT_EQ(c.options.heading_W, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(c.options.fit.max_points, 0);
  EXPECT_EQ(c.options.fit.surface, SurfaceChoice::kPlane);
  ASSERT_EQ(c.options.seed_points_W.size(), 2u);
  EXPECT_EQ(c.options.seed_points_W[1], Eigen::Vector3d(4, 5, 6));
  EXPECT_EQ(c.options.threads, 2);
  EXPECT_EQ(c.options.max_slope_deg, 35.0);
  EXPECT_FALSE(c.foot.has_value());
  EXPECT_EQ(ParsePipelineConfig("", "empty.yaml").options.seed_count, 300u);
  // up: auto (and null) leave up to EstimateUp; so do the noise model's auto values.
  const PipelineConfig automatic = ParsePipelineConfig(
      "up: auto\nnoise_floor_m: auto\nnoise_quadratic_per_m: 0.002\nseed_method: dense\n"
      "neighborhood_sample: image_lattice\n",
      "auto.yaml");
  EXPECT_FALSE(automatic.options.up_W.has_value());
  EXPECT_FALSE(automatic.options.noise_floor_m.has_value());
  EXPECT_EQ(automatic.options.noise_quadratic_per_m, 0.002);
  EXPECT_EQ(automatic.options.seed_method, SeedMethod::kDense);
  EXPECT_EQ(automatic.options.neighborhood_sample, NeighborhoodSample::kImageLattice);
  EXPECT_FALSE(ParsePipelineConfig("up: null\n", "null.yaml").options.up_W.has_value());
}

TEST(PipelineConfig, ErrorsNameFileLineAndKey) {
  const std::string unknown = ErrorOf("seed_count: 3\nradius: 0.1\n");
  EXPECT_NE(unknown.find("test.yaml:2"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("'radius'"), std::string::npos) << unknown;
  EXPECT_NE(unknown.find("unknown key"), std::string::npos) << unknown;
  const std::string nested = ErrorOf("fit:\n  max_point: 3\n");
  EXPECT_NE(nested.find("'fit.max_point'"), std::string::npos) << nested;
  const std::string type = ErrorOf("max_slope_deg: steep\n");
  EXPECT_NE(type.find("'max_slope_deg'"), std::string::npos) << type;
  EXPECT_NE(type.find("a number"), std::string::npos) << type;
  EXPECT_NE(ErrorOf("seed_count: -3\n").find("'seed_count'"), std::string::npos);
  EXPECT_NE(ErrorOf("seed_count: 2.5\n").find("'seed_count'"), std::string::npos);
  EXPECT_NE(ErrorOf("up: [0, 1]\n").find("'up'"), std::string::npos);
  EXPECT_NE(ErrorOf("up: [0, 1, x]\n").find("'up[2]'"), std::string::npos);
  EXPECT_NE(ErrorOf("fit:\n  constrain_apex: maybe\n").find("'fit.constrain_apex'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("fit: 3\n").find("'fit'"), std::string::npos);
  EXPECT_NE(ErrorOf("seed_method: random\n").find("'seed_method'"), std::string::npos);
  EXPECT_NE(ErrorOf("neighborhood_sample: grid\n").find("'neighborhood_sample'"),
            std::string::npos);
  EXPECT_NE(ErrorOf("fit:\n  surface: cone\n").find("'fit.surface'"), std::string::npos);
  EXPECT_NE(ErrorOf("foot: box:1\n").find("'foot'"), std::string::npos);
  EXPECT_NE(ErrorOf("score:\n  margin_scale_m: [1]\n").find("'score.margin_scale_m'"),
            std::string::npos);
  // A value of the right type that breaks its rule.
  const std::string rule = ErrorOf("max_slope_deg: 120\n");
  EXPECT_NE(rule.find("test.yaml"), std::string::npos) << rule;
  EXPECT_NE(rule.find("max_slope_deg"), std::string::npos) << rule;
  // Syntax errors and documents that are not mappings.
  EXPECT_NE(ErrorOf("seed_count: [1\n").find("test.yaml:"), std::string::npos);
  EXPECT_NE(ErrorOf("- 1\n- 2\n").find("mapping"), std::string::npos);
  EXPECT_THROW(ReadPipelineConfig("/nonexistent/config.yaml"), ParseError);
}

}  // namespace
}  // namespace foothold

// The pipeline's bad inputs: clouds without valid points give an empty map, bad options throw
// naming the option.
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/fitting/fit_options.h"
#include "foothold/fitting/robust_loss.h"
#include "foothold/patch/boundary.h"
#include "foothold/patch/patch.h"
#include "foothold/pipeline/pipeline.h"
#include "pipeline/scene_cloud.h"

namespace foothold {
namespace {

std::string ErrorOf(const PipelineOptions& options) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  try {
    RunPipeline(test::SceneScan(80, 60).cloud, *foot, options);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(PipelineInputs, EmptyAndAllNanCloudsGiveEmptyMaps) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PointCloud empty;
  PointCloud nan;
  nan.points.assign(100, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  nan.width = 10;
  nan.height = 10;
  for (const PointCloud* cloud : {&empty, &nan}) {
    PipelineOptions options;
    const PipelineResult spread = RunPipeline(*cloud, *foot, options);
    EXPECT_TRUE(spread.seeds.empty());
    EXPECT_TRUE(spread.map.patches().empty());
    options.seed_points_W = {{0.0, 0.0, 0.0}};
    EXPECT_TRUE(RunPipeline(*cloud, *foot, options).seeds.empty());
    options.seed_points_W.clear();
    options.seed_method = SeedMethod::kSalient;
    EXPECT_TRUE(RunPipeline(*cloud, *foot, options).seeds.empty());
  }
}

TEST(PipelineInputs, ZeroSeedsGiveAnEmptyMap) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PipelineOptions options;
  options.seed_count = 0;
  EXPECT_TRUE(RunPipeline(test::SceneScan(80, 60).cloud, *foot, options).seeds.empty());
}

TEST(PipelineInputs, BadOptionsAreRejectedByName) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  struct Case {
    const char* field;
    void (*set)(PipelineOptions&);
  };
  const Case cases[] = {
      {"radius_m", [](PipelineOptions& o) { o.radius_m = -0.1; }},
      {"max_slope_deg", [](PipelineOptions& o) { o.max_slope_deg = 0.0; }},
      {"max_slope_deg", [](PipelineOptions& o) { o.max_slope_deg = 91.0; }},
      {"up", [](PipelineOptions& o) { o.up_W = Eigen::Vector3d::Zero(); }},
      {"heading", [](PipelineOptions& o) { o.heading_W = Eigen::Vector3d::Zero(); }},
      {"viewpoint",
       [](PipelineOptions& o) {
         o.viewpoint_W = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
       }},
      {"threads", [](PipelineOptions& o) { o.threads = -1; }},
      {"cell_size_m", [](PipelineOptions& o) { o.cell_size_m = -1.0; }},
      {"spread_candidates", [](PipelineOptions& o) { o.spread_candidates = 0; }},
      {"residual_reach_m", [](PipelineOptions& o) { o.residual_reach_m = 0.0; }},
      {"residual_threshold_m", [](PipelineOptions& o) { o.residual_threshold_m = -1.0; }},
      {"contact_tolerance_m", [](PipelineOptions& o) { o.contact_tolerance_m = 0.0; }},
      {"salient_normal_radius_m", [](PipelineOptions& o) { o.salient_normal_radius_m = 0.0; }},
      {"score.margin_scale_m", [](PipelineOptions& o) { o.score.margin_scale_m = 0.0; }},
      {"score.unstable_factor", [](PipelineOptions& o) { o.score.unstable_factor = 2.0; }},
      {"max_residual_m", [](PipelineOptions& o) { o.fit.max_residual_m = -1.0; }},
  };
  for (const Case& c : cases) {
    PipelineOptions options;
    c.set(options);
    const std::string error = ErrorOf(options);
    EXPECT_NE(error.find(c.field), std::string::npos) << c.field << ": " << error;
  }
  PipelineOptions options;
  options.seed_points_W = {{nan, 0.0, 0.0}};
  EXPECT_NE(ErrorOf(options).find("seed_points[0]"), std::string::npos);
}

TEST(PipelineInputs, SeedMethodNames) {
  EXPECT_EQ(SeedMethodFromString("spread"), SeedMethod::kSpread);
  EXPECT_EQ(SeedMethodFromString(ToString(SeedMethod::kSalient)), SeedMethod::kSalient);
  EXPECT_THROW(SeedMethodFromString("random", "--seed-method"), std::invalid_argument);
  for (const SeedOutcome o : {SeedOutcome::kFoothold, SeedOutcome::kNoPatch, SeedOutcome::kRejected,
                              SeedOutcome::kTooSteep, SeedOutcome::kNoContact}) {
    EXPECT_NE(ToString(o), "unknown");
  }
}

// Every enum name reader reads what ToString writes, and rejects anything else with one message
// form: `<field> = "<text>": must be one of <names>` (common/enum_text.h).
template <typename E, typename Read>
void ExpectReaderOfNames(Read read, E last, const std::string& names) {
  for (std::size_t i = 0; i <= static_cast<std::size_t>(last); ++i) {
    const E e = static_cast<E>(i);
    EXPECT_EQ(read(ToString(e), "f"), e) << ToString(e);
  }
  try {
    read("bogus", "f");
    ADD_FAILURE() << "no throw for bogus";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "f = \"bogus\": must be one of " + names);
  }
}

TEST(EnumNames, EveryReaderReadsToStringAndNamesTheChoices) {
  ExpectReaderOfNames(&SeedMethodFromString, SeedMethod::kSalient,
                      "ground, dense, spread, salient");
  ExpectReaderOfNames(&SurfaceTypeFromString, SurfaceType::kCylinder,
                      "plane, elliptic_paraboloid, hyperbolic_paraboloid, cylindric_paraboloid, "
                      "circular_paraboloid, sphere, cylinder");
  ExpectReaderOfNames(&BoundaryTypeFromString, BoundaryType::kQuad,
                      "circle, ellipse, rectangle, quad");
  ExpectReaderOfNames(&RobustLossFromString, RobustLoss::kCauchy, "none, huber, cauchy");
  ExpectReaderOfNames(&SurfaceChoiceFromString, SurfaceChoice::kCylinder,
                      "auto, plane, paraboloid, sphere, cylinder");
}

}  // namespace
}  // namespace foothold

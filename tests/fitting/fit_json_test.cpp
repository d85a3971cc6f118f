// The JSON of a fit at a seed: the patch's fields read back as a patch record, the validation
// values, null for tests not reached, and no patch fields when there is no patch.
#include "foothold/fitting/fit_json.h"

#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/io/patch_json.h"

namespace foothold {
namespace {

std::vector<Eigen::Vector3d> Bowl(double noise_scale) {
  std::vector<Eigen::Vector3d> points;
  // A 2.5 mm grid: dense enough that every coverage cell (the smallest are near the centre)
  // holds points.
  for (int i = -40; i <= 40; ++i) {
    for (int j = -40; j <= 40; ++j) {
      const double x = 0.0025 * i, y = 0.0025 * j;
      // A deterministic ripple as "noise", so the residual is not zero.
      const double z = 0.5 * 4.0 * (x * x + y * y) + noise_scale * std::sin(37.0 * i + 11.0 * j);
      points.emplace_back(x, y, z);
    }
  }
  return points;
}

SeedFit FitOf(const std::vector<Eigen::Vector3d>& points, const FitOptions& options) {
  SeedFit seed_fit;
  seed_fit.seed_W = {0.0, 0.0, 0.0};
  seed_fit.num_points = points.size();
  seed_fit.fit = FitPatch(points, options);
  return seed_fit;
}

TEST(SeedFitToJson, AnAcceptedFitIsAPatchRecordWithItsValidation) {
  FitOptions options;
  options.viewpoint_W = {0.0, 0.0, 1.0};
  const SeedFit seed_fit = FitOf(Bowl(1e-4), options);
  ASSERT_TRUE(seed_fit.fit.accepted()) << seed_fit.fit.message;
  const nlohmann::json j = SeedFitToJson(seed_fit);

  const PatchRecord record = PatchRecordFromJson(j);
  EXPECT_EQ(PatchToJson(record.patch), PatchToJson(*seed_fit.fit.patch));
  EXPECT_EQ(j["seed"], nlohmann::json({0.0, 0.0, 0.0}));
  EXPECT_EQ(j["num_points"], 81 * 81);
  EXPECT_TRUE(j["valid"].get<bool>());
  EXPECT_EQ(j["residual"].get<double>(), seed_fit.fit.rms_distance_m);
  EXPECT_EQ(j["coverage"].get<double>(), seed_fit.fit.coverage);
  EXPECT_EQ(j["curvature_extent"].get<double>(), seed_fit.fit.curvature_extent);
  EXPECT_EQ(j["fit_status"], "converged");
  EXPECT_EQ(j["iterations"], seed_fit.fit.surface.iterations);
  EXPECT_FALSE(j.contains("rejected_by"));
  ASSERT_TRUE(seed_fit.fit.surface.has_covariance);
  ASSERT_EQ(j["covariance"].size(), 8u);
  for (int r = 0; r < 8; ++r) {
    ASSERT_EQ(j["covariance"][r].size(), 8u);
    for (int c = 0; c < 8; ++c) {
      EXPECT_EQ(j["covariance"][r][c].get<double>(), seed_fit.fit.surface.covariance(r, c));
    }
  }
}

TEST(SeedFitToJson, ARejectedFitSaysWhichTestWithNullForTestsNotReached) {
  FitOptions options;
  options.viewpoint_W = {0.0, 0.0, 1.0};
  options.max_residual_m = 1e-5;  // below the 1e-4 m ripple
  const SeedFit seed_fit = FitOf(Bowl(1e-4), options);
  ASSERT_EQ(seed_fit.fit.rejection, PatchRejection::kResidual);
  const nlohmann::json j = SeedFitToJson(seed_fit);
  EXPECT_NO_THROW(PatchRecordFromJson(j));
  EXPECT_FALSE(j["valid"].get<bool>());
  EXPECT_TRUE(j["coverage"].is_null());  // after the residual test: not reached
  EXPECT_EQ(j["rejected_by"]["test"], "residual");
  EXPECT_EQ(j["rejected_by"]["value"].get<double>(), seed_fit.fit.rejected_value);
  EXPECT_EQ(j["rejected_by"]["threshold"].get<double>(), 1e-5);
  EXPECT_EQ(j["rejected_by"]["message"], seed_fit.fit.message);
}

TEST(SeedFitToJson, AFitWithoutAPatchHasNoPatchFields) {
  const SeedFit seed_fit = FitOf({{0, 0, 0}, {1, 0, 0}}, FitOptions{});
  ASSERT_FALSE(seed_fit.fit.patch.has_value());
  const nlohmann::json j = SeedFitToJson(seed_fit);
  for (const char* field : {"surface", "boundary", "k", "d", "r", "t"}) {
    EXPECT_FALSE(j.contains(field)) << field;
  }
  EXPECT_FALSE(j["valid"].get<bool>());
  EXPECT_EQ(j["fit_status"], "too_few_points");
  EXPECT_TRUE(j["covariance"].is_null());
  EXPECT_TRUE(j["residual"].is_null());
  EXPECT_EQ(j["rejected_by"]["test"], "too_few_points");
  EXPECT_EQ(j["rejected_by"]["value"], 2);
  EXPECT_EQ(j["rejected_by"]["threshold"], 10);
}

TEST(FitSummaryJson, WriteReadWriteIsIdentical) {
  FitOptions options;
  options.viewpoint_W = {0.0, 0.0, 1.0};
  FitOptions strict = options;
  strict.max_residual_m = 1e-5;
  for (const SeedFit& seed_fit : {FitOf(Bowl(1e-4), options), FitOf(Bowl(1e-4), strict),
                                  FitOf({{0, 0, 0}, {1, 0, 0}}, FitOptions{})}) {
    const nlohmann::json j = FitSummaryToJson(SummarizeFit(seed_fit));
    const FitSummary back = FitSummaryFromJson(nlohmann::json::parse(j.dump()));
    EXPECT_EQ(FitSummaryToJson(back).dump(), j.dump());
    EXPECT_EQ(back.rejection, seed_fit.fit.rejection);
    EXPECT_EQ(back.status, seed_fit.fit.surface.status);
    EXPECT_EQ(back.covariance.has_value(), seed_fit.fit.surface.has_covariance);
    for (const auto& [key, value] : j.items()) EXPECT_TRUE(IsFitSummaryField(key)) << key;
  }
}

TEST(FitSummaryJson, BadFieldsThrowNamingThem) {
  FitOptions options;
  options.viewpoint_W = {0.0, 0.0, 1.0};
  const nlohmann::json good = SeedFitToJson(FitOf(Bowl(1e-4), options));
  const auto message = [](const nlohmann::json& j) {
    try {
      FitSummaryFromJson(j, "patches[1]");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("(no exception)");
  };
  nlohmann::json j = good;
  j["fit_status"] = "done";
  EXPECT_NE(message(j).find("patches[1].fit_status = \"done\": must be one of"), std::string::npos)
      << message(j);
  j = good;
  j["covariance"][2][5] = "x";
  EXPECT_NE(message(j).find("patches[1].covariance[2][5] = \"x\""), std::string::npos)
      << message(j);
  j = good;
  j.erase("num_points");
  EXPECT_NE(message(j).find("patches[1].num_points = (missing)"), std::string::npos) << message(j);
  j = good;
  j["valid"] = false;
  EXPECT_NE(message(j).find("patches[1].rejected_by = (missing)"), std::string::npos) << message(j);
}

TEST(FitDocumentToJson, ListsFitsWithAPatchAndWithout) {
  FitOptions options;
  options.viewpoint_W = {0.0, 0.0, 1.0};
  const std::vector<SeedFit> fits = {FitOf(Bowl(1e-4), options),
                                     FitOf({{0, 0, 0}, {1, 0, 0}}, FitOptions{})};
  const nlohmann::json doc = FitDocumentToJson("a.pcd", 0.12, {0.0, 0.0, 1.0}, fits);
  EXPECT_EQ(doc["cloud"], "a.pcd");
  EXPECT_EQ(doc["radius"], 0.12);
  EXPECT_EQ(doc["viewpoint"], nlohmann::json({0.0, 0.0, 1.0}));
  EXPECT_EQ(doc["patches"], nlohmann::json::array({SeedFitToJson(fits[0])}));
  EXPECT_EQ(doc["failed"], nlohmann::json::array({SeedFitToJson(fits[1])}));
  EXPECT_TRUE(FitDocumentToJson("a.pcd", std::nullopt, {0.0, 0.0, 0.0}, {})["radius"].is_null());
}

}  // namespace
}  // namespace foothold

// The JSON of a map entry: a foothold with every typed part written, read and written again gives
// the same JSON; unknown fields ride along in `extra`; bad fields throw naming them.
#include "foothold/map/map_json.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/contact/rectangular_foot.h"

namespace foothold {
namespace {

MapPatch FullFoothold() {
  const Patch patch(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.15),
                    Pose(Eigen::Vector3d(0.1, -0.2, 0.3), Eigen::Vector3d(1.5, -0.5, 0.3)));
  const RectangularFoot sole(0.2, 0.1);
  const std::vector<Eigen::Vector3f> cloud = {Eigen::Vector3f(1.5f, -0.5f, 0.31f)};
  ContactQuery query;
  query.cloud_W = cloud;
  ContactAnalysis analysis = AnalyzeContact(patch, sole, query);
  const Pose X_WS = analysis.contact->X_WS;
  MapPatch p{patch, X_WS.t(), X_WS.R().col(0), 0.0};
  FitSummary fit;
  fit.seed_W = {1.5, -0.5, 0.3};
  fit.num_points = 412;
  fit.rms_distance_m = 1.25e-3;
  fit.coverage = 0.93;
  fit.curvature_extent = 0.0;
  fit.iterations = 7;
  fit.covariance = Eigen::Matrix<double, 8, 8>::Identity() * 1e-6;
  (*fit.covariance)(2, 3) = std::nan("");
  p.fit = fit;
  p.contact = std::move(analysis);
  p.slope_rad = 0.31;
  p.noise_sigma_m = 0.004;
  p.footprint = FootprintCheck{32, 0, 31, true, 2};
  p.score_terms = ScoreFoothold(1e-3, true, 0.04, 0.31, 0.6, 1.25e-3, 0.01);
  p.score = p.score_terms->score;
  p.extra = {{"id", "left"}, {"frame", 12}};
  return p;
}

std::string MessageOf(const nlohmann::json& j) {
  try {
    MapPatchFromJson(j, "patches[4]");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(MapPatchJson, WriteReadWriteIsIdentical) {
  const MapPatch p = FullFoothold();
  const nlohmann::json j = MapPatchToJson(p);
  for (const char* field :
       {"surface", "seed", "covariance", "contained", "yaw_intervals", "contact", "slope",
        "noise_sigma", "footprint", "score_terms", "score", "foothold", "id", "frame"}) {
    EXPECT_TRUE(j.contains(field)) << field;
  }
  const MapPatch back = MapPatchFromJson(nlohmann::json::parse(j.dump()));
  EXPECT_EQ(MapPatchToJson(back).dump(), j.dump());
  EXPECT_EQ(back.p_W, p.p_W);
  EXPECT_EQ(back.heading_W, p.heading_W);
  EXPECT_EQ(back.score_terms->score, p.score);
  EXPECT_EQ(back.score_terms->stability, p.score_terms->stability);
  EXPECT_EQ(back.contact->contact->X_WS.t(), p.contact->contact->X_WS.t());
  EXPECT_EQ(back.contact->contact->residual->rms_m, p.contact->contact->residual->rms_m);
  EXPECT_EQ(back.footprint->supported, 31u);
  EXPECT_EQ(back.fit->num_points, 412u);
  EXPECT_TRUE(std::isnan((*back.fit->covariance)(2, 3)));
  EXPECT_EQ(back.extra, p.extra);
}

TEST(MapPatchJson, ABarePatchHasOnlyItsPlace) {
  const MapPatch bare{Patch(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.1), Pose()),
                      Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::UnitX(), 0.5};
  const nlohmann::json j = MapPatchToJson(bare);
  EXPECT_EQ(j.size(), 8u);  // the six patch fields, score and foothold
  const MapPatch back = MapPatchFromJson(j);
  EXPECT_FALSE(back.fit || back.contact || back.slope_rad || back.noise_sigma_m || back.footprint ||
               back.score_terms);
  EXPECT_EQ(MapPatchToJson(back), j);
}

TEST(MapPatchJson, BadFieldsThrowNamingThem) {
  const nlohmann::json good = MapPatchToJson(FullFoothold());
  nlohmann::json j = good;
  j.erase("contained");
  EXPECT_NE(MessageOf(j).find("patches[4].contained = (missing)"), std::string::npos)
      << MessageOf(j);
  j = good;
  j["contact"] = nullptr;
  EXPECT_NE(MessageOf(j).find("patches[4].contact = null"), std::string::npos) << MessageOf(j);
  j = good;
  j["contact"]["margin"] = "wide";
  EXPECT_NE(MessageOf(j).find("patches[4].contact.margin = \"wide\""), std::string::npos)
      << MessageOf(j);
  j = good;
  j["score_terms"].erase("fit");
  EXPECT_NE(MessageOf(j).find("patches[4].score_terms.fit = (missing)"), std::string::npos)
      << MessageOf(j);
  j = good;
  j["slope"] = true;
  EXPECT_NE(MessageOf(j).find("patches[4].slope = true"), std::string::npos) << MessageOf(j);
  j = good;
  j["foothold"]["heading"] = {1, 0};
  EXPECT_NE(MessageOf(j).find("patches[4].foothold.heading"), std::string::npos) << MessageOf(j);
  MapPatch p = FullFoothold();
  p.extra["score"] = 3;
  EXPECT_THROW(MapPatchToJson(p), std::invalid_argument);
}

}  // namespace
}  // namespace foothold

// The JSON of contacts and footprint checks read back: every contact type written, read and
// written again gives the same JSON, and a bad field throws naming it.
#include "foothold/contact/contact_json.h"

#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/contact/rectangular_foot.h"
#include "foothold/contact/spherical_foot.h"

namespace foothold {
namespace {

const Pose kTilted(Eigen::Vector3d(0.4, -0.2, 0.9), Eigen::Vector3d(1.5, -0.5, 0.3));

// Contacts of every type: points (a sole in a bowl, a ball on a dome), a line (a sole across a
// half-cylinder), a surface (a sole on a plane), with and without a positive residual.
std::vector<ContactAnalysis> Analyses() {
  const RectangularFoot sole(0.2, 0.1);
  const SphericalFoot ball(0.04);
  const std::vector<Eigen::Vector3f> cloud = {Eigen::Vector3f(1.5f, -0.5f, 0.31f),
                                              Eigen::Vector3f(50, 50, 50)};
  ContactQuery with_cloud;
  with_cloud.cloud_W = cloud;
  const ContactQuery bare;
  std::vector<ContactAnalysis> out;
  out.push_back(AnalyzeContact(
      Patch(SurfaceType::kCircularParaboloid, {4, 4}, Boundary::Circle(0.2), kTilted), sole,
      with_cloud));
  out.push_back(AnalyzeContact(
      Patch(SurfaceType::kCylinder, {0, -3}, Boundary::Rectangle(0.3, 0.2), kTilted), sole, bare));
  out.push_back(AnalyzeContact(Patch(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.15), kTilted),
                               sole, with_cloud));
  out.push_back(AnalyzeContact(
      Patch(SurfaceType::kSphere, {-5, -5}, Boundary::Circle(0.1), kTilted), ball, with_cloud));
  return out;
}

std::string MessageOf(const nlohmann::json& j) {
  try {
    ContactFromJson(j, "c");
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST(ContactJson, WriteReadWriteIsIdentical) {
  std::vector<ContactType> types;
  for (const ContactAnalysis& a : Analyses()) {
    ASSERT_TRUE(a.contact.has_value()) << a.reason;
    types.push_back(a.contact->set.type);
    const nlohmann::json j = ContactToJson(*a.contact);
    const Contact back = ContactFromJson(nlohmann::json::parse(j.dump()));
    EXPECT_EQ(ContactToJson(back).dump(), j.dump());
    EXPECT_EQ(back.X_WS.r(), a.contact->X_WS.r());
    EXPECT_EQ(back.X_WS.t(), a.contact->X_WS.t());
    EXPECT_EQ(back.set.AllPoints(), a.contact->set.AllPoints());
    EXPECT_EQ(back.set.points_L, a.contact->set.points_L);
    EXPECT_EQ(back.support.width_m, a.contact->support.width_m);
    EXPECT_EQ(back.support.non_collinear, a.contact->support.non_collinear);
    EXPECT_EQ(back.residual.has_value(), a.contact->residual.has_value());
    EXPECT_EQ(YawIntervalsFromJson(YawIntervalsToJson(a.yaw_intervals), "y"), a.yaw_intervals);
  }
  EXPECT_EQ(types, (std::vector<ContactType>{ContactType::kPoints, ContactType::kLine,
                                             ContactType::kSurface, ContactType::kPoints}));
}

TEST(ContactJson, BadFieldsThrowNamingThem) {
  const ContactAnalysis a = Analyses()[0];
  const nlohmann::json good = ContactToJson(*a.contact);
  nlohmann::json j = good;
  j.erase("pose");
  EXPECT_NE(MessageOf(j).find("c.pose = (missing)"), std::string::npos) << MessageOf(j);
  j = good;
  j["pose"]["t"][1] = "a";
  EXPECT_NE(MessageOf(j).find("c.pose.t[1] = \"a\": must be a number"), std::string::npos)
      << MessageOf(j);
  j = good;
  j["type"] = "blob";
  EXPECT_NE(MessageOf(j).find("c.type = \"blob\": must be one of"), std::string::npos)
      << MessageOf(j);
  j = good;
  j["lines"] = {{{9, 9, 9}, {8, 8, 8}}};
  EXPECT_NE(MessageOf(j).find("c.points[0]"), std::string::npos) << MessageOf(j);
  j = good;
  j["points_above"] = -1;
  EXPECT_NE(MessageOf(j).find("c.points_above = -1"), std::string::npos) << MessageOf(j);
  j = good;
  j["stable"] = 1;
  EXPECT_NE(MessageOf(j).find("c.stable = 1: must be true or false"), std::string::npos)
      << MessageOf(j);
  EXPECT_THROW(YawIntervalsFromJson(nlohmann::json::parse("[[1, 0.5]]"), "y"),
               std::invalid_argument);
}

TEST(FootprintCheckJson, RoundTripsAndNamesBadFields) {
  FootprintCheck check;
  check.cells = 32;
  check.unseen = 1;
  check.supported = 30;
  check.centre_supported = true;
  check.points_high = 4;
  check.points_shadowing = 7;
  const nlohmann::json j = FootprintCheckToJson(check);
  EXPECT_EQ(j["points_shadowing"], 7);
  EXPECT_EQ(FootprintCheckToJson(FootprintCheckFromJson(nlohmann::json::parse(j.dump()))), j);
  // A map written before points_shadowing was counted reads with none.
  nlohmann::json old = j;
  old.erase("points_shadowing");
  EXPECT_EQ(FootprintCheckFromJson(old).points_shadowing, 0u);
  nlohmann::json bad = j;
  bad["unseen"] = 0.5;
  try {
    FootprintCheckFromJson(bad, "patches[2].footprint");
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("patches[2].footprint.unseen = 0.5"), std::string::npos)
        << e.what();
  }
}

TEST(ContactDocumentToJson, ListsEachAnalysisWithItsPatchIndex) {
  const RectangularFoot sole(0.2, 0.1);
  const std::vector<ContactAnalysis> analyses = {
      AnalyzeContact(Patch(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.15), kTilted), sole,
                     ContactQuery{}),
      AnalyzeContact(Patch(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.05), kTilted), sole,
                     ContactQuery{})};
  const nlohmann::json doc = ContactDocumentToJson(sole, analyses);
  EXPECT_EQ(doc["foot"], "rect:0.2x0.1");
  ASSERT_EQ(doc["contacts"].size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    nlohmann::json expected = ContactToJson(analyses[i]);
    expected["patch"] = i;
    EXPECT_EQ(doc["contacts"][i], expected);
  }
  EXPECT_TRUE(doc["contacts"][1]["contact"].is_null());
}

}  // namespace
}  // namespace foothold

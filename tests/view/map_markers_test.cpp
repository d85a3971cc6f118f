// The map's markers: every patch vertex on its patch, lifted along its normal, and inside its
// boundary; every sole vertex on the sole's footprint in the contact pose; the contact points
// as given; the colours those of the HTML viewer; and bad input rejected by name.
#include "foothold/view/map_markers.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "foothold/geometry/pose.h"
#include "foothold/io/patch_json.h"
#include "view/embedded_scripts.h"

namespace foothold {
namespace {

nlohmann::json TwoPatchMap(const std::string& foot) {
  nlohmann::json map = nlohmann::json::parse(R"json({
    "patches": [
      {"surface": "circular_paraboloid", "boundary": "circle", "k": [2.0, 2.0], "d": [0.14],
       "r": [0.1, -0.2, 0], "t": [-0.3, 0.05, 0.03]},
      {"surface": "plane", "boundary": "quad", "k": [0, 0], "d": [0.2, 0.18, 0.2, 0.16, 0.7],
       "r": [0, 0, 0.2], "t": [0.25, 0.0, 0.04],
       "contact": {"pose": {"r": [0.05, 0, 0.5], "t": [0.25, 0.0, 0.04]},
                   "points_world": [[0.33, 0.05, 0.04], [0.17, -0.05, 0.04]]}}
    ]})json");
  map["foot"] = foot;
  return map;
}

const MapMarker& Find(const std::vector<MapMarker>& markers, const std::string& ns) {
  for (const MapMarker& m : markers) {
    if (m.ns == ns) return m;
  }
  throw std::logic_error("no marker " + ns);
}

TEST(MapMarkers, FiveMarkersInAFixedOrderEvenForNoMap) {
  for (const nlohmann::json& map : {nlohmann::json(nullptr), nlohmann::json::object()}) {
    const std::vector<MapMarker> markers = MapMarkers(map);
    ASSERT_EQ(markers.size(), 5u);
    const char* names[] = {"patches", "soles", "left_soles", "right_soles", "contact_points"};
    for (std::size_t i = 0; i < 5; ++i) {
      EXPECT_EQ(markers[i].ns, names[i]);
      EXPECT_TRUE(markers[i].points_W.empty());
    }
  }
}

TEST(MapMarkers, PatchVerticesLieOnTheirPatchLiftedAlongTheNormal) {
  const nlohmann::json map = TwoPatchMap("rect:0.20x0.10");
  MapMarkerOptions options;
  options.lift_m = 0.01;
  options.patch_resolution = 4;
  const std::vector<MapMarker> markers = MapMarkers(map, options);
  const MapMarker& patches = Find(markers, "patches");
  EXPECT_EQ(patches.shape, MapMarkerShape::kTriangleList);
  // MakeMesh: M (2 R - 1) triangles per patch, M = 8 R.
  const std::size_t per_patch = 3 * 32 * 7;
  ASSERT_EQ(patches.points_W.size(), 2 * per_patch);
  for (std::size_t i = 0; i < patches.points_W.size(); ++i) {
    const Patch patch = PatchFromJson(map["patches"][i / per_patch]);
    // Undo the lift: the point lies at u on the surface plus lift times the normal there, and
    // the normal's tilt moves u only to second order for these gentle patches, so solve for u
    // by a few fixed-point steps.
    const Eigen::Vector3d p_W = patches.points_W[i];
    Eigen::Vector2d u = patch.pose().ToLocal(p_W).head<2>();
    for (int it = 0; it < 20; ++it) {
      u = patch.pose().ToLocal(p_W - options.lift_m * patch.NormalWorld(u)).head<2>();
    }
    const Eigen::Vector3d on_W = p_W - options.lift_m * patch.NormalWorld(u);
    EXPECT_LT((on_W - patch.SurfacePointWorld(u)).norm(), 1e-9) << i;
    EXPECT_TRUE(patch.boundary().Contains(u, 1e-9)) << i;
  }
}

TEST(MapMarkers, FlatSoleIsTheFootprintInTheContactPosePlane) {
  const nlohmann::json map = TwoPatchMap("rect:0.20x0.10");
  const MapMarkerOptions options;
  const std::vector<MapMarker> markers = MapMarkers(map, options);
  const MapMarker& soles = Find(markers, "soles");
  EXPECT_EQ(soles.shape, MapMarkerShape::kTriangleList);
  ASSERT_EQ(soles.points_W.size(), 6u);  // a rectangle: two triangles
  const Pose X_WS(Eigen::Vector3d(0.05, 0, 0.5), Eigen::Vector3d(0.25, 0.0, 0.04));
  for (const Eigen::Vector3d& p_W : soles.points_W) {
    const Eigen::Vector3d p_S = X_WS.ToLocal(p_W);
    EXPECT_NEAR(std::abs(p_S.x()), 0.10, 1e-12);
    EXPECT_NEAR(std::abs(p_S.y()), 0.05, 1e-12);
    EXPECT_NEAR(p_S.z(), 1.5 * options.lift_m, 1e-12);
  }
  const MapMarker& points = Find(markers, "contact_points");
  EXPECT_EQ(points.shape, MapMarkerShape::kSphereList);
  EXPECT_EQ(points.diameter_m, options.point_diameter_m);
  ASSERT_EQ(points.points_W.size(), 2u);
  EXPECT_EQ(points.points_W[0], Eigen::Vector3d(0.33, 0.05, 0.04));
  EXPECT_EQ(points.points_W[1], Eigen::Vector3d(0.17, -0.05, 0.04));
  EXPECT_TRUE(Find(markers, "left_soles").points_W.empty());
  EXPECT_TRUE(Find(markers, "right_soles").points_W.empty());
}

TEST(MapMarkers, SphericalFootIsASphereRestingOnThePose) {
  const std::vector<MapMarker> markers = MapMarkers(TwoPatchMap("sphere:0.03"));
  const MapMarker& soles = Find(markers, "soles");
  EXPECT_EQ(soles.shape, MapMarkerShape::kSphereList);
  EXPECT_DOUBLE_EQ(soles.diameter_m, 0.06);
  ASSERT_EQ(soles.points_W.size(), 1u);
  const Pose X_WS(Eigen::Vector3d(0.05, 0, 0.5), Eigen::Vector3d(0.25, 0.0, 0.04));
  EXPECT_LT((X_WS.ToLocal(soles.points_W[0]) - Eigen::Vector3d(0, 0, 0.03 + 0.0075)).norm(), 1e-12);
}

TEST(MapMarkers, PlanStepsGoToTheirSide) {
  nlohmann::json map = TwoPatchMap("rect:0.20x0.10");
  map["patches"].push_back(map["patches"][1]);
  map["patches"][1]["side"] = "left";
  map["patches"][2]["side"] = "right";
  const std::vector<MapMarker> markers = MapMarkers(map);
  EXPECT_TRUE(Find(markers, "soles").points_W.empty());
  EXPECT_EQ(Find(markers, "left_soles").points_W.size(), 6u);
  EXPECT_EQ(Find(markers, "right_soles").points_W.size(), 6u);
}

TEST(MapMarkers, InvalidEntriesAreLeftOut) {
  nlohmann::json map = TwoPatchMap("rect:0.20x0.10");
  map["patches"][0]["k"] = "curved";                              // not a patch: no surface
  map["patches"][1]["contact"]["pose"] = 3;                       // no sole
  map["patches"][1]["contact"]["points_world"][0] = {1, "a", 2};  // one point left out
  map["patches"].push_back(17);
  const std::vector<MapMarker> markers = MapMarkers(map);
  EXPECT_EQ(Find(markers, "patches").points_W.size(), 3u * 48 * 11);  // resolution 6
  EXPECT_TRUE(Find(markers, "soles").points_W.empty());
  EXPECT_EQ(Find(markers, "contact_points").points_W.size(), 1u);
  // An unknown foot draws no sole, and the rest stays.
  map = TwoPatchMap("wheel:0.3");
  EXPECT_TRUE(Find(MapMarkers(map), "soles").points_W.empty());
  EXPECT_EQ(Find(MapMarkers(map), "contact_points").points_W.size(), 2u);
}

// viewer.js (embedded in the HTML view) holds the colours as PATCH_RGB = 0xd42a1e, ...
TEST(MapMarkers, ColoursAreTheHtmlViewersOwn) {
  const std::string script(internal::ViewerJs());
  const std::vector<MapMarker> markers = MapMarkers(nullptr);
  const std::pair<const char*, const char*> names[] = {{"patches", "PATCH_RGB"},
                                                       {"soles", "SOLE_RGB"},
                                                       {"left_soles", "LEFT_RGB"},
                                                       {"right_soles", "RIGHT_RGB"},
                                                       {"contact_points", "POINT_RGB"}};
  for (const auto& [ns, constant] : names) {
    // Plain string search: std::regex under the sanitizers trips GCC 12's -Wmaybe-uninitialized.
    const std::string key = std::string(constant) + " = 0x";
    const std::size_t at = script.find(key);
    ASSERT_NE(at, std::string::npos) << constant;
    const unsigned long rgb = std::stoul(script.substr(at + key.size(), 6), nullptr, 16);
    const MapMarker& m = Find(markers, ns);
    EXPECT_EQ(std::lround(255 * m.rgba[0]), static_cast<long>((rgb >> 16) & 0xff)) << ns;
    EXPECT_EQ(std::lround(255 * m.rgba[1]), static_cast<long>((rgb >> 8) & 0xff)) << ns;
    EXPECT_EQ(std::lround(255 * m.rgba[2]), static_cast<long>(rgb & 0xff)) << ns;
    EXPECT_EQ(m.rgba[3], 1.0f) << ns;
  }
}

TEST(MapMarkers, RejectsBadInput) {
  auto message = [](const nlohmann::json& map, const MapMarkerOptions& options) {
    try {
      MapMarkers(map, options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  EXPECT_NE(message(nlohmann::json::array(), {}).find("map"), std::string::npos);
  EXPECT_NE(message({{"patches", 3}}, {}).find("map.patches"), std::string::npos);
  MapMarkerOptions o;
  o.lift_m = -1.0;
  EXPECT_NE(message(nullptr, o).find("lift_m"), std::string::npos);
  o = {};
  o.point_diameter_m = 0.0;
  EXPECT_NE(message(nullptr, o).find("point_diameter_m"), std::string::npos);
  o = {};
  o.patch_resolution = 65;
  EXPECT_NE(message(nullptr, o).find("patch_resolution"), std::string::npos);
}

}  // namespace
}  // namespace foothold

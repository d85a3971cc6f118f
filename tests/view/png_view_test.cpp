// The PNG view: it decodes, has the asked size, and shows the patch red, the sole green and the
// contact-point yellow exactly when the map has them.
#include "foothold/view/png_view.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <gtest/gtest.h>

#include "foothold/scene/simulate_scan.h"
#include "support/test_data.h"
#include "view/read_png.h"

namespace foothold {
namespace {

PointCloud WavyCloud() {
  PointCloud cloud;
  cloud.width = 120;
  cloud.height = 80;
  for (int row = 0; row < 80; ++row) {
    for (int col = 0; col < 120; ++col) {
      const float x = -0.6f + 1.2f * col / 119, y = -0.4f + 0.8f * row / 79;
      cloud.points.emplace_back(x, y, 0.03f * std::sin(6.0f * x));
    }
  }
  cloud.points[17] = Eigen::Vector3f::Constant(std::nanf(""));
  return cloud;
}

nlohmann::json TwoPatchMap() {
  return nlohmann::json::parse(R"json({
    "foot": "rect:0.20x0.10",
    "patches": [
      {"surface": "circular_paraboloid", "boundary": "circle", "k": [2.0, 2.0], "d": [0.14],
       "r": [0, 0, 0], "t": [-0.3, 0.05, 0.03]},
      {"surface": "plane", "boundary": "quad", "k": [0, 0], "d": [0.2, 0.18, 0.2, 0.16, 0.7],
       "r": [0, 0, 0.2], "t": [0.25, 0.0, 0.04],
       "contact": {"pose": {"r": [0, 0, 0.5], "t": [0.25, 0.0, 0.04]},
                   "points_world": [[0.33, 0.05, 0.04], [0.17, -0.05, 0.04]]}}
    ]})json");
}

bool IsContactYellow(const std::uint8_t* p) {
  return p[0] > 235 && p[1] > 190 && p[1] < 230 && p[2] < 25;
}

struct Colours {
  int red = 0, green = 0, yellow = 0;
};

Colours Render(const std::filesystem::path& path, const PointCloud& cloud,
               const nlohmann::json& map, int width = 400, int height = 300) {
  WritePngView(path, cloud, map, width, height);
  const test::RgbaImage image = test::ReadPng(path);
  EXPECT_TRUE(image.error.empty()) << image.error;
  EXPECT_EQ(image.width, width);
  EXPECT_EQ(image.height, height);
  return {test::CountPixels(image, test::IsPatchRed), test::CountPixels(image, test::IsSoleGreen),
          test::CountPixels(image, IsContactYellow)};
}

std::string Bytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(PngView, ShowsPatchesSoleAndContactPoints) {
  const std::filesystem::path dir = test::MakeTempDir("png_view");
  const Colours with = Render(dir / "map.png", WavyCloud(), TwoPatchMap());
  EXPECT_GT(with.red, 3000);
  EXPECT_GT(with.green, 500);
  EXPECT_GT(with.yellow, 10);
  const Colours without = Render(dir / "bare.png", WavyCloud(), nullptr);
  EXPECT_EQ(without.red, 0);
  EXPECT_EQ(without.green, 0);
  EXPECT_EQ(without.yellow, 0);
  std::filesystem::remove_all(dir);
}

TEST(PngView, SphericalFootIsDrawn) {
  nlohmann::json map = TwoPatchMap();
  map["foot"] = "sphere:0.05";
  const std::filesystem::path dir = test::MakeTempDir("png_view");
  EXPECT_GT(Render(dir / "sphere.png", WavyCloud(), map).green, 300);
  map["foot"] = "hexagon:3";  // not understood: no sole
  EXPECT_EQ(Render(dir / "none.png", WavyCloud(), map).green, 0);
  std::filesystem::remove_all(dir);
}

TEST(PngView, SameInputSameBytes) {
  const std::filesystem::path dir = test::MakeTempDir("png_view");
  WritePngView(dir / "a.png", WavyCloud(), TwoPatchMap(), 320, 200);
  WritePngView(dir / "b.png", WavyCloud(), TwoPatchMap(), 320, 200);
  EXPECT_EQ(Bytes(dir / "a.png"), Bytes(dir / "b.png"));
  std::filesystem::remove_all(dir);
}

TEST(PngView, SimulatedSceneWithTallPicture) {
  const DepthCamera camera{CameraIntrinsics::Scaled(160, 120), DepthCamera::DefaultCameraPose(),
                           DepthNoiseModel()};
  const SimulatedScan scan = SimulateScan(DefaultTerrain(), camera, 3);
  nlohmann::json map = {{"up", {0, 0, 1}}, {"patches", nlohmann::json::array()}};
  map["patches"].push_back({{"surface", "sphere"},
                            {"boundary", "circle"},
                            {"k", {-10.0}},
                            {"d", {0.07}},
                            {"r", {0, 0, 0}},
                            {"t", {1.40, 0.02, 0.06}}});
  const std::filesystem::path dir = test::MakeTempDir("png_view");
  const Colours colours = Render(dir / "scene.png", scan.cloud, map, 200, 400);
  EXPECT_GT(colours.red, 30);
  EXPECT_EQ(colours.green, 0);
  std::filesystem::remove_all(dir);
}

TEST(PngView, MissingAndInvalidEntriesAreSkipped) {
  nlohmann::json map = TwoPatchMap();
  map["patches"].push_back({{"surface", "sphere"}});
  map["patches"].push_back({{"surface", "sphere"},
                            {"boundary", "circle"},
                            {"k", {-30.0}},
                            {"d", {0.1}},
                            {"r", {0, 0, 0}},
                            {"t", {0, 0, 0}}});  // |k| r > 1
  map["patches"].push_back("text");
  map["patches"][1]["contact"]["pose"]["t"] = {0, "x", 0};
  map["up"] = {0, 0, 0};
  const std::filesystem::path dir = test::MakeTempDir("png_view");
  const Colours colours = Render(dir / "skip.png", WavyCloud(), map);
  EXPECT_GT(colours.red, 3000);
  EXPECT_EQ(colours.green, 0);  // the only contact pose is broken
  // Nothing at all to draw still makes a picture.
  Render(dir / "empty.png", PointCloud(), nlohmann::json::object());
  std::filesystem::remove_all(dir);
}

TEST(PngView, BadInputThrows) {
  const std::filesystem::path dir = test::MakeTempDir("png_view");
  EXPECT_THROW(WritePngView(dir / "a.png", WavyCloud(), nullptr, 8, 100), std::invalid_argument);
  EXPECT_THROW(WritePngView(dir / "a.png", WavyCloud(), nullptr, 100, 9000), std::invalid_argument);
  EXPECT_THROW(WritePngView(dir / "a.png", WavyCloud(), nlohmann::json::array(), 100, 100),
               std::invalid_argument);
  EXPECT_THROW(WritePngView(dir / "a.png", WavyCloud(), {{"patches", {{"a", 1}}}}, 100, 100),
               std::invalid_argument);
  EXPECT_THROW(WritePngView(dir / "no" / "folder" / "a.png", WavyCloud(), nullptr, 100, 100),
               std::runtime_error);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace foothold

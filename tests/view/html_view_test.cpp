// The HTML view: the page's structure, then end to end in headless Chromium (software WebGL):
// it loads without errors, and its screenshot shows the patches in red and the sole in green.
#include "foothold/view/html_view.h"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "support/chromium.h"
#include "support/run_command.h"
#include "support/test_data.h"
#include "view/read_png.h"

namespace foothold {
namespace {

/// A 1.2 m x 0.8 m wavy ground grid, organized, with a few NaN holes.
PointCloud WavyCloud(int width = 120, int height = 80) {
  PointCloud cloud;
  cloud.width = static_cast<std::uint32_t>(width);
  cloud.height = static_cast<std::uint32_t>(height);
  for (int row = 0; row < height; ++row) {
    for (int col = 0; col < width; ++col) {
      const float x = -0.6f + 1.2f * col / (width - 1);
      const float y = -0.4f + 0.8f * row / (height - 1);
      const bool hole = (row * width + col) % 37 == 0;
      cloud.points.push_back(hole ? Eigen::Vector3f::Constant(std::nanf(""))
                                  : Eigen::Vector3f(x, y, 0.03f * std::sin(6.0f * x)));
    }
  }
  cloud.sensor_origin = Eigen::Vector3d(-1.0, 0.0, 1.0);
  cloud.has_viewpoint = true;
  return cloud;
}

/// Two patches; the second holds a contact of a rectangular sole.
nlohmann::json TwoPatchMap() {
  return nlohmann::json::parse(R"json({
    "foot": "rect:0.20x0.10",
    "up": [0, 0, 1],
    "patches": [
      {"surface": "circular_paraboloid", "boundary": "circle", "k": [2.0, 2.0], "d": [0.14],
       "r": [0, 0, 0], "t": [-0.3, 0.05, 0.03], "residual": 0.0021,
       "positive_residual": 0.0004, "score": 0.5},
      {"surface": "plane", "boundary": "rectangle", "k": [0, 0], "d": [0.2, 0.13],
       "r": [0, 0, 0.2], "t": [0.25, 0.0, 0.04], "residual": 0.0011,
       "yaw_intervals": [[0.0, 0.6], [2.5, 3.8]],
       "contact": {"pose": {"r": [0, 0, 0.5], "t": [0.25, 0.0, 0.04]},
                   "points_world": [[0.33, 0.05, 0.04], [0.17, -0.05, 0.04]],
                   "type": "polygon"}}
    ]})json");
}

std::string ReadText(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

/// The JSON inside <script ... id="<id>">...</script>.
nlohmann::json EmbeddedJson(const std::string& page, const std::string& id) {
  const std::string open = "id=\"" + id + "\">";
  const std::size_t begin = page.find(open);
  if (begin == std::string::npos) return nullptr;
  const std::size_t end = page.find("</script>", begin);
  return nlohmann::json::parse(page.substr(begin + open.size(), end - begin - open.size()));
}

TEST(HtmlView, PageIsSelfContained) {
  const std::filesystem::path dir = test::MakeTempDir("html_view");
  WriteHtmlView(dir / "view.html", WavyCloud(), TwoPatchMap());
  const std::string page = ReadText(dir / "view.html");
  EXPECT_EQ(page.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(page.find("<script src"), std::string::npos);
  EXPECT_EQ(page.find("<link"), std::string::npos);
  EXPECT_NE(page.find("THREE.OrbitControls"), std::string::npos);
  EXPECT_NE(page.find("Three.js Authors"), std::string::npos) << "three.js is inlined";
  const nlohmann::json map = EmbeddedJson(page, "foothold-map");
  EXPECT_EQ(map, TwoPatchMap());
  const nlohmann::json cloud = EmbeddedJson(page, "foothold-cloud");
  const std::size_t valid = 120 * 80 - (120 * 80 + 36) / 37;
  EXPECT_EQ(cloud["count"], valid);
  EXPECT_EQ(cloud["total"], valid);
  EXPECT_EQ(cloud["stride"], 1);
  EXPECT_EQ(cloud["points"].get<std::string>().size(), (valid * 12 + 2) / 3 * 4);
  EXPECT_EQ(cloud["sensor"], nlohmann::json({-1.0, 0.0, 1.0}));
  std::filesystem::remove_all(dir);
}

TEST(HtmlView, LargeCloudsAreSubsampled) {
  PointCloud cloud;
  for (int i = 0; i < 450001; ++i) cloud.points.emplace_back(i * 1e-5f, 0.0f, 0.0f);
  cloud.width = static_cast<std::uint32_t>(cloud.points.size());
  const std::filesystem::path dir = test::MakeTempDir("html_view");
  WriteHtmlView(dir / "view.html", cloud, nullptr);
  const nlohmann::json info = EmbeddedJson(ReadText(dir / "view.html"), "foothold-cloud");
  EXPECT_EQ(info["stride"], 3);
  EXPECT_EQ(info["count"], 150001);
  EXPECT_LE(info["count"].get<std::size_t>(), kHtmlViewMaxPoints);
  EXPECT_EQ(info["sensor"], nullptr);
  std::filesystem::remove_all(dir);
}

TEST(HtmlView, MapTextCannotCloseTheScript) {
  nlohmann::json map = TwoPatchMap();
  map["patches"][0]["note"] = "</script><script>document.title='owned'</script>";
  const std::filesystem::path dir = test::MakeTempDir("html_view");
  WriteHtmlView(dir / "view.html", WavyCloud(), map);
  const std::string page = ReadText(dir / "view.html");
  EXPECT_EQ(page.find("document.title='owned'</script>"), std::string::npos);
  EXPECT_EQ(EmbeddedJson(page, "foothold-map"), map);
  std::filesystem::remove_all(dir);
}

TEST(HtmlView, BadInputThrows) {
  const std::filesystem::path dir = test::MakeTempDir("html_view");
  EXPECT_THROW(WriteHtmlView(dir / "a.html", WavyCloud(), nlohmann::json::array()),
               std::invalid_argument);
  EXPECT_THROW(WriteHtmlView(dir / "a.html", WavyCloud(), {{"patches", 3}}), std::invalid_argument);
  EXPECT_THROW(WriteHtmlView(dir / "no" / "such" / "folder.html", WavyCloud(), nullptr),
               std::runtime_error);
  std::filesystem::remove_all(dir);
}

std::string PageTitle(const std::string& dom) {
  const std::size_t begin = dom.find("<title>");
  const std::size_t end = dom.find("</title>");
  if (begin == std::string::npos || end == std::string::npos) return "(no title)";
  return dom.substr(begin + 7, end - begin - 7);
}

TEST(HtmlViewInChromium, LoadsWithoutErrorsAndShowsPatchesAndSole) {
  FOOTHOLD_REQUIRE_CHROMIUM(chromium);
  const std::filesystem::path dir = test::MakeTempDir("html_view_chromium");
  WriteHtmlView(dir / "view.html", WavyCloud(), TwoPatchMap());
  const std::string url = "file://" + (dir / "view.html").string();

  // The DOM after loading, with patch 1's panel open ("#select=1", as a click would).
  const test::CommandResult dom =
      test::RunCommand(test::ChromiumCommand(chromium, dir, "--dump-dom", url + "#select=1"));
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  EXPECT_EQ(PageTitle(dom.out), "ok") << "the page reported an error";
  EXPECT_EQ(dom.err.find("Uncaught"), std::string::npos) << dom.err;
  EXPECT_EQ(dom.err.find("ERROR:CONSOLE"), std::string::npos) << dom.err;
  EXPECT_NE(dom.out.find("9340 points, 2 patches, 1 contacts, foot rect:0.20x0.10"),
            std::string::npos);
  EXPECT_NE(dom.out.find("Patch 1"), std::string::npos);
  EXPECT_NE(dom.out.find("<th>residual</th><td>0.0011</td>"), std::string::npos);
  EXPECT_NE(dom.out.find("34.38"), std::string::npos) << "yaw intervals in degrees (0.6 rad)";
  EXPECT_NE(dom.out.find("type: polygon"), std::string::npos);

  const std::filesystem::path shot = dir / "shot.png";
  const test::CommandResult run =
      test::RunCommand(test::ChromiumCommand(chromium, dir, "--screenshot=" + shot.string(), url));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const test::RgbaImage image = test::ReadPng(shot);
  ASSERT_TRUE(image.error.empty()) << image.error;
  ASSERT_EQ(image.width, 800);
  ASSERT_EQ(image.height, 600);
  // The legend (bottom) has a small red and green swatch; count away from it and the info box.
  const int red = test::CountPixels(image, test::IsPatchRed, 60, 60);
  const int green = test::CountPixels(image, test::IsSoleGreen, 60, 60);
  EXPECT_GT(red, 3000) << "patch red pixels";
  EXPECT_GT(green, 500) << "sole green pixels";

  // Without the map, neither colour appears: they come from the patches and the sole.
  WriteHtmlView(dir / "bare.html", WavyCloud(), nullptr);
  const std::filesystem::path bare_shot = dir / "bare.png";
  ASSERT_EQ(
      test::RunCommand(test::ChromiumCommand(chromium, dir, "--screenshot=" + bare_shot.string(),
                                             "file://" + (dir / "bare.html").string()))
          .exit_code,
      0);
  const test::RgbaImage bare = test::ReadPng(bare_shot);
  ASSERT_TRUE(bare.error.empty()) << bare.error;
  EXPECT_EQ(test::CountPixels(bare, test::IsPatchRed, 60, 60), 0);
  EXPECT_EQ(test::CountPixels(bare, test::IsSoleGreen, 60, 60), 0);
  std::filesystem::remove_all(dir);
}

TEST(HtmlViewInChromium, BrokenPatchesAreSkippedNotFatal) {
  FOOTHOLD_REQUIRE_CHROMIUM(chromium);
  nlohmann::json map = TwoPatchMap();
  map["patches"].push_back({{"surface", "sphere"}});  // no parameters
  map["patches"].push_back({{"surface", "torus"},
                            {"boundary", "circle"},  // unknown surface
                            {"k", {1}},
                            {"d", {0.1}},
                            {"r", {0, 0, 0}},
                            {"t", {0, 0, 0}}});
  map["patches"].push_back(42);
  map["patches"][1]["contact"]["pose"] = "garbage";
  map["foot"] = "hexagon:3";
  const std::filesystem::path dir = test::MakeTempDir("html_view_chromium");
  WriteHtmlView(dir / "view.html", WavyCloud(), map);
  const test::CommandResult dom = test::RunCommand(
      test::ChromiumCommand(chromium, dir, "--dump-dom", "file://" + (dir / "view.html").string()));
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  EXPECT_EQ(PageTitle(dom.out), "ok");
  EXPECT_NE(dom.out.find("2 patches (3 not drawn"), std::string::npos);
  EXPECT_NE(dom.out.find("(not understood)"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace foothold

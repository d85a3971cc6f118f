// The pipeline's map seen: its HTML view of the simulated scene loads in headless Chromium
// without errors, shows the patches in red and the soles in green, and a foothold's panel shows
// its numbers; its PNG picture shows them too.
#include <filesystem>
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/map_file.h"
#include "foothold/pipeline/pipeline.h"
#include "foothold/view/html_view.h"
#include "foothold/view/png_view.h"
#include "pipeline/scene_cloud.h"
#include "support/chromium.h"
#include "support/run_command.h"
#include "support/test_data.h"
#include "view/read_png.h"

namespace foothold {
namespace {

nlohmann::json SceneMap(const PointCloud& cloud) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.20x0.10");
  PipelineOptions options;
  options.seed_count = 60;
  options.threads = 0;
  return MapFileToJson(RunPipeline(cloud, *foot, options), *foot);
}

TEST(PipelineView, PngShowsPatchesAndSoles) {
  const PointCloud& cloud = test::SceneScan(320, 240).cloud;
  const nlohmann::json map = SceneMap(cloud);
  ASSERT_GT(map["patches"].size(), 10u);
  const std::filesystem::path dir = test::MakeTempDir("pipeline_png");
  WritePngView(dir / "map.png", cloud, map, 640, 480);
  const test::RgbaImage image = test::ReadPng(dir / "map.png");
  ASSERT_TRUE(image.error.empty()) << image.error;
  EXPECT_GT(test::CountPixels(image, test::IsPatchRed), 200);
  EXPECT_GT(test::CountPixels(image, test::IsSoleGreen), 200);
  std::filesystem::remove_all(dir);
}

TEST(PipelineView, HtmlLoadsInChromiumAndShowsTheFootholds) {
  FOOTHOLD_REQUIRE_CHROMIUM(chromium);
  const PointCloud& cloud = test::SceneScan(320, 240).cloud;
  const nlohmann::json map = SceneMap(cloud);
  const std::filesystem::path dir = test::MakeTempDir("pipeline_html");
  WriteHtmlView(dir / "map.html", cloud, map);
  const std::string url = "file://" + (dir / "map.html").string();

  const test::CommandResult dom =
      test::RunCommand(test::ChromiumCommand(chromium, dir, "--dump-dom", url + "#select=0"));
  ASSERT_EQ(dom.exit_code, 0) << dom.err;
  EXPECT_NE(dom.out.find("<title>ok</title>"), std::string::npos) << "the page reported an error";
  EXPECT_EQ(dom.err.find("Uncaught"), std::string::npos) << dom.err;
  EXPECT_EQ(dom.err.find("ERROR:CONSOLE"), std::string::npos) << dom.err;
  EXPECT_NE(dom.out.find("Patch 0"), std::string::npos);
  for (const char* row :
       {"<th>score</th>", "<th>surface</th>", "<th>k</th>", "<th>residual</th>",
        "<th>positive residual (m)</th>", "<th>yaw_intervals</th>", "<th>contact type</th>"}) {
    EXPECT_NE(dom.out.find(row), std::string::npos) << row;
  }

  const std::filesystem::path shot = dir / "shot.png";
  const test::CommandResult run =
      test::RunCommand(test::ChromiumCommand(chromium, dir, "--screenshot=" + shot.string(), url));
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const test::RgbaImage image = test::ReadPng(shot);
  ASSERT_TRUE(image.error.empty()) << image.error;
  EXPECT_GT(test::CountPixels(image, test::IsPatchRed, 60, 60), 300) << "patch red pixels";
  EXPECT_GT(test::CountPixels(image, test::IsSoleGreen, 60, 60), 300) << "sole green pixels";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace foothold

// Reading the real sensor clouds: from disk (file read + parse) and from memory (parse only).
// The clouds are read from $FOOTHOLD_REAL_DATA (default ../shared/data/real).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "foothold/io/cloud_io.h"
#include "foothold/io/depth_image.h"
#include "foothold/io/pcd.h"

namespace {

std::filesystem::path RealFile(const char* name) {
  const char* env = std::getenv("FOOTHOLD_REAL_DATA");
  return std::filesystem::path(env != nullptr ? env : "../shared/data/real") / name;
}

std::vector<std::byte> Load(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::vector<char> chars((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<std::byte> bytes(chars.size());
  for (std::size_t i = 0; i < chars.size(); ++i) bytes[i] = static_cast<std::byte>(chars[i]);
  return bytes;
}

foothold::CloudReadOptions TumOptions() {
  foothold::CloudReadOptions options;
  options.depth_units_per_meter = 5000;
  options.intrinsics = foothold::PinholeIntrinsics{525, 525, 319.5, 239.5};
  return options;
}

void BM_ReadCloudFromDisk(benchmark::State& state, const char* name) {
  const std::filesystem::path path = RealFile(name);
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("real data missing: set FOOTHOLD_REAL_DATA");
    return;
  }
  const foothold::CloudReadOptions options = TumOptions();
  std::size_t points = 0;
  for (auto _ : state) {
    const foothold::PointCloud cloud = foothold::ReadCloud(path, options);
    points = cloud.size();
    benchmark::DoNotOptimize(cloud.points.data());
  }
  state.counters["points"] = static_cast<double>(points);
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points));
}

void BM_ParsePcdInMemory(benchmark::State& state, const char* name) {
  const std::filesystem::path path = RealFile(name);
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("real data missing: set FOOTHOLD_REAL_DATA");
    return;
  }
  const std::vector<std::byte> bytes = Load(path);
  std::size_t points = 0;
  for (auto _ : state) {
    const foothold::PointCloud cloud = foothold::ReadPcd(bytes, name);
    points = cloud.size();
    benchmark::DoNotOptimize(cloud.points.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * points));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes.size()));
}

void BM_DepthPngToCloud(benchmark::State& state) {
  const std::filesystem::path path = RealFile("TUM_depth.png");
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("real data missing: set FOOTHOLD_REAL_DATA");
    return;
  }
  const foothold::DepthImage image = foothold::ReadDepthPng(path);
  for (auto _ : state) {
    const foothold::PointCloud cloud =
        foothold::DepthImageToCloud(image, {525, 525, 319.5, 239.5}, 5000);
    benchmark::DoNotOptimize(cloud.points.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * image.depth.size()));
}

}  // namespace

#define FOOTHOLD_REAL_BENCHMARKS(fn)                                                      \
  BENCHMARK_CAPTURE(fn, terrain_med, "terrain_med.pcd")->Unit(benchmark::kMillisecond);   \
  BENCHMARK_CAPTURE(fn, tilted_steps, "tilted-steps.pcd")->Unit(benchmark::kMillisecond); \
  BENCHMARK_CAPTURE(fn, stair_0000, "0000_cloud.pcd")->Unit(benchmark::kMillisecond);     \
  BENCHMARK_CAPTURE(fn, region_growing, "region_growing_rgb_tutorial.pcd")                \
      ->Unit(benchmark::kMillisecond);                                                    \
  BENCHMARK_CAPTURE(fn, table_scene_mug, "table_scene_mug_stereo_textured.pcd")           \
      ->Unit(benchmark::kMillisecond)

FOOTHOLD_REAL_BENCHMARKS(BM_ReadCloudFromDisk);
BENCHMARK_CAPTURE(BM_ReadCloudFromDisk, tum_depth_png, "TUM_depth.png")
    ->Unit(benchmark::kMillisecond);
FOOTHOLD_REAL_BENCHMARKS(BM_ParsePcdInMemory);
BENCHMARK(BM_DepthPngToCloud)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();

// The pipeline's result does not depend on the number of threads (bit for bit); run under
// ThreadSanitizer by the test command.
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/pipeline/map_file.h"
#include "foothold/pipeline/pipeline.h"
#include "pipeline/scene_cloud.h"

namespace foothold {
namespace {

TEST(PipelineThreads, OneAndManyThreadsGiveTheSameResult) {
  const SimulatedScan& scan = test::SceneScan(160, 120);
  for (const char* spec : {"rect:0.20x0.10", "sphere:0.05"}) {
    const std::unique_ptr<Foot> foot = ParseFoot(spec);
    PipelineOptions options;
    options.seed_count = 40;
    options.threads = 1;
    const PipelineResult one = RunPipeline(scan.cloud, *foot, options);
    const std::string expected = MapFileToJson(one, *foot).dump();
    EXPECT_FALSE(one.map.patches().empty()) << spec;
    for (const int threads : {2, 4, 7}) {
      options.threads = threads;
      std::size_t calls = 0;
      const PipelineResult many =
          RunPipeline(scan.cloud, *foot, options,
                      [&calls](std::string_view, std::size_t, std::size_t) { ++calls; });
      EXPECT_EQ(MapFileToJson(many, *foot).dump(), expected) << spec << ", " << threads;
      EXPECT_EQ(calls, 2 * many.seeds.size());
      ASSERT_EQ(many.seeds.size(), one.seeds.size());
      for (std::size_t s = 0; s < one.seeds.size(); ++s) {
        EXPECT_EQ(many.seeds[s].outcome, one.seeds[s].outcome);
        EXPECT_EQ(many.seeds[s].map_index, one.seeds[s].map_index);
      }
    }
  }
}

}  // namespace
}  // namespace foothold

#include "frame_processor.h"

#include <cstdio>
#include <stdexcept>

#include "foothold/common/error.h"
#include "foothold/contact/foot_factory.h"
#include "foothold/mapping/mapper_json.h"
#include "foothold/pipeline/map_file.h"
#include "foothold/pipeline/pipeline.h"

namespace foothold::node {
namespace {

std::string Milliseconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f ms", 1e3 * seconds);
  return text;
}

}  // namespace

FrameProcessor::FrameProcessor(const NodeOptions& options) : options_(options) {
  PipelineConfig config;
  config.options.threads = 0;  // as the CLI: every core unless told otherwise
  if (!options_.config.empty()) config = ReadPipelineConfig(options_.config, config.options);
  if (!options_.foot.empty()) config.foot = options_.foot;
  RequireValue(config.foot.has_value(), "~foot", std::string(""),
               "must name the foot (rect:LxW or sphere:R, m) here or as \"foot\" in ~config");
  foot_text_ = *config.foot;
  try {
    foot_ = ParseFoot(foot_text_);
  } catch (const std::invalid_argument& e) {
    ThrowInvalid("~foot", foot_text_, e.what());
  }
  pipeline_ = config.options;
  if (options_.threads > 0) pipeline_.threads = options_.threads;
  if (options_.seeds > 0) {
    pipeline_.seed_count = static_cast<std::size_t>(options_.seeds);
    pipeline_.seed_points_W.clear();
  }
  if (options_.mode == NodeMode::kMap) {
    MapperOptions mapper;
    mapper.pipeline = pipeline_;
    mapper.pipeline.up_W = Eigen::Vector3d::UnitZ();  // REP 103: a world frame's z is up
    mapper.region_radius_m = options_.region_m;
    mapper.Validate();
    mapper_ = std::make_unique<Mapper>(*foot_, mapper);
  }
  pipeline_.Validate();
}

FrameProcessor::~FrameProcessor() = default;

FrameOutput FrameProcessor::Process(const NodeCloud& in) {
  FrameOutput out;
  std::string frame_id = in.frame_id;
  if (mapper_) {
    RequireValue(in.X_WS.has_value(), "cloud.X_WS", std::string("none"),
                 "a cloud needs its pose in the world frame in map mode");
    const MapUpdate u = mapper_->Add(in.cloud_S, *in.X_WS);
    out.map = MapperMapFileJson(*mapper_);
    out.map["update"] = MapUpdateToJson(u);
    out.footholds = u.map_size;
    out.warning = u.warning;
    frame_id = options_.world_frame;
    out.summary = std::to_string(u.footholds) + " footholds: " + std::to_string(u.added) +
                  " added, " + std::to_string(u.merged) + " merged, " + std::to_string(u.replaced) +
                  " replaced; " + std::to_string(u.changed) + " changed, " +
                  std::to_string(u.evicted) + " evicted; map " + std::to_string(u.map_size) + "; " +
                  Milliseconds(u.transform_s + u.pipeline_timings.total_s + u.fusion_s);
  } else {
    PipelineOptions options = pipeline_;
    // With a world frame, up is its +z, in the cloud's frame (as `foothold run BAG
    // --world-frame`), unless the config fixes up.
    if (in.X_WS.has_value() && !options.up_W.has_value()) {
      options.up_W = in.X_WS->R().transpose() * Eigen::Vector3d::UnitZ();
    }
    const PipelineResult result = RunPipeline(in.cloud_S, *foot_, options);
    out.map = MapFileToJson(result, *foot_);
    out.footholds = result.map.patches().size();
    out.summary = std::to_string(result.seeds.size()) + " seeds, " + std::to_string(out.footholds) +
                  " footholds in the map; " + Milliseconds(result.timings.total_s) + "; " +
                  result.up.explanation;
  }
  out.map["frame_id"] = frame_id;
  out.map["stamp"] = in.stamp;
  out.map["cloud"] = in.index;
  MapMarkerOptions markers;
  markers.patch_resolution = options_.marker_resolution;
  out.markers = MapMarkers(out.map, markers);
  out.summary = "cloud " + std::to_string(in.index) + " (" + in.stamp + "): " + out.summary;
  return out;
}

}  // namespace foothold::node

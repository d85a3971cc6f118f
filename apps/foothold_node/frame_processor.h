// What foothold_node does with one cloud, without ROS: the pipeline on it (NodeMode::kFrames,
// as `foothold run`) or the mapper (NodeMode::kMap, as `foothold map`), and what it publishes:
// the map file's JSON and its markers (view/map_markers.h).
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "foothold/cloud/point_cloud.h"
#include "foothold/contact/foot.h"
#include "foothold/geometry/pose.h"
#include "foothold/mapping/mapper.h"
#include "foothold/pipeline/config.h"
#include "foothold/view/map_markers.h"
#include "node_options.h"

namespace foothold::node {

/// What one cloud gave.
struct FrameOutput {
  /// The map file (map_file.h; in map mode mapper_json.h's, with the frame's "update"), plus
  /// "frame_id" (the frame of the map and of the markers), "stamp" (the cloud's, "sec.nsec")
  /// and "cloud" (the cloud's index among those received).
  nlohmann::json map;
  std::vector<MapMarker> markers;
  std::string summary;  ///< One line for the log.
  std::string warning;  ///< A pose the mapper finds suspect, in words ("" when none).
  std::size_t footholds = 0;
};

/// One cloud as the node received it.
struct NodeCloud {
  PointCloud cloud_S;  ///< In frame_id.
  std::string frame_id;
  std::string stamp;         ///< "sec.nnnnnnnnn".
  std::size_t index = 0;     ///< Among the clouds received.
  std::optional<Pose> X_WS;  ///< The sensor in ~world_frame, when one is set.
};

class FrameProcessor {
 public:
  /// Reads ~config and the foot. @throws foothold::ParseError for the config file,
  ///     std::invalid_argument naming ~foot when there is none or it is not a foot.
  explicit FrameProcessor(const NodeOptions& options);
  ~FrameProcessor();
  FrameProcessor(const FrameProcessor&) = delete;
  FrameProcessor& operator=(const FrameProcessor&) = delete;

  /// Runs the pipeline or the mapper on the cloud.
  /// @throws std::invalid_argument if the cloud breaks ValidatePointCloud, or in map mode comes
  ///     without X_WS.
  FrameOutput Process(const NodeCloud& cloud);

  const NodeOptions& options() const { return options_; }
  /// The pipeline's options (config, then the node's parameters) and the foot's text form.
  const PipelineOptions& pipeline_options() const { return pipeline_; }
  const std::string& foot() const { return foot_text_; }

 private:
  NodeOptions options_;
  PipelineOptions pipeline_;
  std::string foot_text_;
  std::unique_ptr<Foot> foot_;
  std::unique_ptr<Mapper> mapper_;  ///< In map mode.
};

}  // namespace foothold::node

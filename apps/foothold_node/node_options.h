// foothold_node's parameters (its private ROS parameters, ~name), read and checked before the
// node subscribes. The pipeline's own options come from the same YAML config as the CLI's
// (~config, config/default.yaml); ~foot overrides the config's foot.
#pragma once

#include <string>

namespace foothold::node {

/// What the node makes of each cloud.
enum class NodeMode {
  kFrames,  ///< Each cloud its own map, in the cloud's frame (as `foothold run`).
  kMap,     ///< One map in ~world_frame, grown over the clouds (as `foothold map`).
};

struct NodeOptions {
  std::string cloud_topic = "points";  ///< ~cloud_topic: the PointCloud2 topic (or remap it).
  std::string config;                  ///< ~config: a YAML pipeline config file ("": defaults).
  std::string foot;                    ///< ~foot: rect:LxW or sphere:R (m); over the config's.
  /// ~world_frame: where tf gives each cloud's pose (REP 103: odom, map); "" leaves clouds in
  /// their own frame. With it, up is the world's +z.
  std::string world_frame;
  NodeMode mode = NodeMode::kFrames;  ///< ~mode: "frames" or "map" (needs ~world_frame).
  int every = 1;                      ///< ~every: process every K-th cloud received (>= 1).
  int threads = 0;                    ///< ~threads: the pipeline's workers (0: all cores).
  int seeds = 0;                      ///< ~seeds: seeds per cloud (0: the config's).
  double region_m = 5.0;              ///< ~region_m: the map's rolling region radius (m, > 0).
  double tf_timeout_s = 0.1;          ///< ~tf_timeout_s: how long to wait for a pose (s, >= 0).
  int marker_resolution = 6;          ///< ~marker_resolution: a patch marker's rings, [1, 64].
};

/// The node's parameter server, as the options read it (node_io.h in the node, a table in tests).
class NodeParams {
 public:
  virtual ~NodeParams() = default;
  /// Whether ~name is set; if so, its value. @throws std::invalid_argument when it is set with
  ///     another type.
  virtual bool Get(const std::string& name, std::string* value) const = 0;
  virtual bool Get(const std::string& name, int* value) const = 0;
  virtual bool Get(const std::string& name, double* value) const = 0;
};

/// The options, defaults where a parameter is not set.
/// @throws std::invalid_argument naming the parameter, its value and the rule.
NodeOptions ReadNodeOptions(const NodeParams& params);

}  // namespace foothold::node

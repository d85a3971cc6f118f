#include "node_options.h"

#include <cmath>

#include "foothold/common/error.h"

namespace foothold::node {

NodeOptions ReadNodeOptions(const NodeParams& params) {
  NodeOptions o;
  params.Get("cloud_topic", &o.cloud_topic);
  params.Get("config", &o.config);
  params.Get("foot", &o.foot);
  params.Get("world_frame", &o.world_frame);
  std::string mode = "frames";
  params.Get("mode", &mode);
  RequireValue(mode == "frames" || mode == "map", "~mode", mode, "must be \"frames\" or \"map\"");
  o.mode = mode == "map" ? NodeMode::kMap : NodeMode::kFrames;
  params.Get("every", &o.every);
  params.Get("threads", &o.threads);
  params.Get("seeds", &o.seeds);
  params.Get("region_m", &o.region_m);
  params.Get("tf_timeout_s", &o.tf_timeout_s);
  params.Get("marker_resolution", &o.marker_resolution);
  RequireValue(!o.cloud_topic.empty(), "~cloud_topic", o.cloud_topic, "must name a topic");
  RequireValue(o.every >= 1, "~every", o.every, "must be >= 1");
  RequireValue(o.threads >= 0, "~threads", o.threads, "must be >= 0 (0: all cores)");
  RequireValue(o.seeds >= 0, "~seeds", o.seeds, "must be >= 0 (0: the config's)");
  RequireValue(std::isfinite(o.region_m) && o.region_m > 0.0, "~region_m", o.region_m,
               "must be finite and > 0 (m)");
  RequireValue(std::isfinite(o.tf_timeout_s) && o.tf_timeout_s >= 0.0, "~tf_timeout_s",
               o.tf_timeout_s, "must be finite and >= 0 (s)");
  RequireValue(o.marker_resolution >= 1 && o.marker_resolution <= 64, "~marker_resolution",
               o.marker_resolution, "must be in [1, 64]");
  RequireValue(o.mode != NodeMode::kMap || !o.world_frame.empty(), "~world_frame", o.world_frame,
               "must name the world frame (odom, map) in ~mode map");
  return o;
}

}  // namespace foothold::node

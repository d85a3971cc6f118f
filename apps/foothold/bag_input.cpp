#include "bag_input.h"

#include <filesystem>

namespace foothold::cli {

bool IsBagPath(const std::string& path) {
  return std::filesystem::path(path).extension() == ".bag";
}

void AddBagOptions(CLI::App* cmd, BagInput* input, const std::string& world_help) {
  cmd->add_option("--topic", input->topic,
                  "For a ROS 1 bag: its sensor_msgs/PointCloud2 topic (foothold info BAG lists "
                  "them)");
  cmd->add_option("--frames", input->frames,
                  "For a bag: the messages A:B of the topic (indices from 0, B excluded; e.g. "
                  "10:20, :5, 30:)");
  cmd->add_option("--every", input->every, "For a bag: every K-th message of --frames")
      ->check(CLI::PositiveNumber);
  if (!world_help.empty()) cmd->add_option("--world-frame", input->world_frame, world_help);
}

std::string DescribeBagCounts(const BagInput& input, const BagCounts& counts) {
  std::string text = "used " + std::to_string(counts.used) + " of " +
                     std::to_string(counts.selected) + " selected messages (" +
                     std::to_string(counts.messages) + " on " + input.topic + ")";
  const std::size_t skipped = counts.bad_layout + counts.no_pose;
  if (skipped > 0) {
    text += "; skipped " + std::to_string(counts.bad_layout) + " for their layout, " +
            std::to_string(counts.no_pose) + " without a pose; the first: " + counts.first_skip;
  }
  return text;
}

}  // namespace foothold::cli

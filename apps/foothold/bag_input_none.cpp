// foothold built without ROS 1 (FOOTHOLD_BUILD_ROS): a .bag is an input it cannot read.
#include <stdexcept>

#include "bag_input.h"
#include "foothold/common/error.h"

namespace foothold::cli {
namespace {

[[noreturn]] void NoRos(const std::string& path) {
  throw ParseError(path +
                   ": a ROS 1 bag, and this foothold was built without ROS 1 (configure with "
                   "-DFOOTHOLD_BUILD_ROS=ON once scripts/setup.sh has installed Debian's ROS 1 "
                   "packages)");
}

}  // namespace

std::size_t CountBagFrames(const std::string& path, const BagInput&) { NoRos(path); }

BagCounts ForEachBagFrame(const std::string& path, const BagInput&,
                          const std::function<void(BagFrame&)>&) {
  NoRos(path);
}

void RequireWorldFrameForPosedBag(const std::string& path, const BagInput&) { NoRos(path); }

void PrintBagInfo(const std::string& path, bool) { NoRos(path); }

}  // namespace foothold::cli

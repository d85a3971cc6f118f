// libFuzzer target: the PCD reader (io/pcd.h) on arbitrary bytes. It must read them or throw
// foothold::ParseError; a cloud it reads must satisfy ValidatePointCloud and survive a round
// trip through EncodePcd bit for bit.
#include <cstddef>
#include <cstdint>
#include <span>

#include "foothold/cloud/point_cloud.h"
#include "foothold/common/error.h"
#include "foothold/io/pcd.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using foothold::fuzz::Check;
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  foothold::PointCloud cloud;
  try {
    cloud = foothold::ReadPcd(bytes, "fuzz.pcd");
  } catch (const foothold::ParseError&) {
    return 0;
  }
  foothold::ValidatePointCloud(cloud);  // throws (and so crashes the fuzzer) if broken
  Check(cloud.points.size() == std::size_t{cloud.width} * cloud.height);
  const std::vector<std::byte> encoded = foothold::EncodePcd(cloud);
  const foothold::PointCloud back = foothold::ReadPcd(encoded, "fuzz-round-trip.pcd");
  foothold::fuzz::CheckSameCloud(back, cloud);
  return 0;
}

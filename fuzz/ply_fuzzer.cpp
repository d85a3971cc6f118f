// libFuzzer target: the PLY reader (io/ply.h) on arbitrary bytes. It must read them or throw
// foothold::ParseError; a cloud it reads must satisfy ValidatePointCloud and survive a round
// trip through EncodePly (binary little and big endian) bit for bit.
#include <cstddef>
#include <cstdint>
#include <span>

#include "foothold/cloud/point_cloud.h"
#include "foothold/common/error.h"
#include "foothold/io/ply.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using foothold::fuzz::Check;
  const std::span<const std::byte> bytes(reinterpret_cast<const std::byte*>(data), size);
  foothold::PointCloud cloud;
  try {
    cloud = foothold::ReadPly(bytes, "fuzz.ply");
  } catch (const foothold::ParseError&) {
    return 0;
  }
  foothold::ValidatePointCloud(cloud);  // throws (and so crashes the fuzzer) if broken
  Check(cloud.points.size() == std::size_t{cloud.width} * cloud.height);
  Check(!cloud.has_viewpoint);
  for (const foothold::PlyFormat format :
       {foothold::PlyFormat::kBinaryLittleEndian, foothold::PlyFormat::kBinaryBigEndian}) {
    const std::vector<std::byte> encoded = foothold::EncodePly(cloud, format);
    const foothold::PointCloud back = foothold::ReadPly(encoded, "fuzz-round-trip.ply");
    foothold::fuzz::CheckSameCloud(back, cloud);
  }
  return 0;
}

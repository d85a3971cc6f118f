// libFuzzer target: DecodePointCloud2 (cloud/point_cloud2.h) on arbitrary layouts and bytes.
// The input's first bytes give the layout (height, width, point_step, row padding, byte order,
// up to 6 fields of names x/y/z/rgb/intensity with any offset, datatype and count), the rest is
// the data. Either the layout is refused with std::invalid_argument, or the cloud is
// height x width points that ValidatePointCloud accepts, each point finite or all NaN, with a
// colour per point exactly when an rgb field of 4 bytes was given.
#include <cstddef>
#include <cstdint>
#include <span>
#include <stdexcept>

#include "foothold/cloud/point_cloud2.h"
#include "fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using foothold::fuzz::Check;
  if (size < 6) return 0;
  static const char* const kNames[] = {"x", "y", "z", "rgb", "intensity"};
  foothold::PointCloud2Message m;
  m.height = data[0] % 9;
  m.width = data[1] % 17;
  m.point_step = data[2] % 41;
  m.row_step = m.width * m.point_step + data[3] % 5;
  m.is_bigendian = (data[4] & 1) != 0;
  const std::size_t fields = data[5] % 7;
  std::size_t at = 6;
  for (std::size_t f = 0; f < fields && at + 4 <= size; ++f, at += 4) {
    m.fields.push_back({kNames[data[at] % 5], static_cast<std::uint32_t>(data[at + 1] % 48),
                        static_cast<std::uint8_t>(data[at + 2] % 10),
                        static_cast<std::uint32_t>(data[at + 3] % 3)});
  }
  m.data = std::span<const std::uint8_t>(data + at, size - at);
  foothold::PointCloud cloud;
  try {
    cloud = foothold::DecodePointCloud2(m);
  } catch (const std::invalid_argument&) {
    return 0;
  }
  foothold::ValidatePointCloud(cloud);
  const std::size_t n = std::size_t{m.width} * m.height;
  Check(cloud.size() == n);
  Check(cloud.fields.size() == m.fields.size());
  for (const Eigen::Vector3f& p : cloud.points) {
    Check(p.allFinite() || p.array().isNaN().all());
  }
  bool colour = false;
  for (const foothold::PointCloud2Field& f : m.fields) {
    colour = colour || (f.name == "rgb" && (f.datatype == 6 || f.datatype == 7));
  }
  Check(cloud.HasColour() == (colour && n > 0));
  return 0;
}

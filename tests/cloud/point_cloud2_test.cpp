// DecodePointCloud2 against an independent encoder: random layouts (the eight datatypes, any
// field order and offsets, padding, organized or not, both byte orders), NaN points, colour, and
// every bad layout failing with the field named.
#include "foothold/cloud/point_cloud2.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/thrown_message.h"

namespace foothold {
namespace {

using test::ThrownMessage;

// Writes `value` as the datatype at `at`, in the given byte order, byte by byte (big-endian:
// most significant byte first), independently of the decoder's loads.
void Store(std::uint8_t* at, std::uint8_t datatype, double value, bool big_endian) {
  std::uint64_t bits = 0;
  int size = 0;
  switch (datatype) {
    case 1:
      bits = static_cast<std::uint8_t>(static_cast<std::int8_t>(value));
      size = 1;
      break;
    case 2:
      bits = static_cast<std::uint8_t>(value);
      size = 1;
      break;
    case 3:
      bits = static_cast<std::uint16_t>(static_cast<std::int16_t>(value));
      size = 2;
      break;
    case 4:
      bits = static_cast<std::uint16_t>(value);
      size = 2;
      break;
    case 5:
      bits = static_cast<std::uint32_t>(static_cast<std::int32_t>(value));
      size = 4;
      break;
    case 6:
      bits = static_cast<std::uint32_t>(value);
      size = 4;
      break;
    case 7: {
      const float f = static_cast<float>(value);
      std::uint32_t u;
      std::memcpy(&u, &f, 4);
      bits = u;
      size = 4;
      break;
    }
    case 8:
      std::memcpy(&bits, &value, 8);
      size = 8;
      break;
  }
  for (int b = 0; b < size; ++b) {
    const auto byte = static_cast<std::uint8_t>(bits >> (8 * b));
    at[big_endian ? size - 1 - b : b] = byte;
  }
}

int Size(std::uint8_t datatype) {
  return datatype <= 2 ? 1 : datatype <= 4 ? 2 : datatype <= 7 ? 4 : 8;
}

// A value that the datatype holds exactly and that float holds exactly.
double ExactValue(std::uint8_t datatype, std::mt19937& rng) {
  std::uniform_int_distribution<int> small(-100, 100);
  switch (datatype) {
    case 2:
    case 4:
    case 6:
      return std::abs(small(rng));
    case 7:
    case 8:
      return std::ldexp(small(rng), -5);
    default:
      return small(rng);
  }
}

struct Encoded {
  PointCloud2Message message;
  std::vector<std::uint8_t> bytes;
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint32_t> rgba;
};

// A random layout: x, y, z of random datatypes, an extra int field, maybe rgb, shuffled order,
// random gaps; random grid, row padding and byte order; some points NaN (float x only).
Encoded RandomCloud(std::mt19937& rng) {
  Encoded e;
  std::uniform_int_distribution<int> type(1, 8), gap(0, 5), dim(1, 6), coin(0, 1);
  std::vector<PointCloud2Field> fields = {{"x", 0, static_cast<std::uint8_t>(type(rng)), 1},
                                          {"y", 0, static_cast<std::uint8_t>(type(rng)), 1},
                                          {"z", 0, static_cast<std::uint8_t>(type(rng)), 1},
                                          {"ring", 0, 4, 1}};
  const bool with_colour = coin(rng) == 1;
  if (with_colour) fields.push_back({"rgb", 0, 7, 1});
  std::shuffle(fields.begin(), fields.end(), rng);
  std::uint32_t offset = 0;
  for (PointCloud2Field& f : fields) {
    offset += static_cast<std::uint32_t>(gap(rng));
    f.offset = offset;
    offset += static_cast<std::uint32_t>(Size(f.datatype));
  }
  PointCloud2Message& m = e.message;
  m.fields = fields;
  m.point_step = offset + static_cast<std::uint32_t>(gap(rng));
  m.width = static_cast<std::uint32_t>(dim(rng));
  m.height = static_cast<std::uint32_t>(dim(rng));
  m.row_step = m.width * m.point_step + static_cast<std::uint32_t>(gap(rng));
  m.is_bigendian = coin(rng) == 1;
  e.bytes.assign(std::size_t{m.row_step} * m.height, 0xab);
  for (std::uint32_t r = 0; r < m.height; ++r) {
    for (std::uint32_t c = 0; c < m.width; ++c) {
      std::uint8_t* point =
          e.bytes.data() + std::size_t{r} * m.row_step + std::size_t{c} * m.point_step;
      Eigen::Vector3f p;
      std::uint32_t colour = static_cast<std::uint32_t>(rng());
      for (const PointCloud2Field& f : fields) {
        if (f.name == "ring") {
          Store(point + f.offset, f.datatype, 7, m.is_bigendian);
          continue;
        }
        if (f.name == "rgb") {
          float bits;
          colour &= 0x00ffffffu;  // a float with these bits is finite
          std::memcpy(&bits, &colour, 4);
          Store(point + f.offset, f.datatype, bits, m.is_bigendian);
          continue;
        }
        const double v = ExactValue(f.datatype, rng);
        Store(point + f.offset, f.datatype, v, m.is_bigendian);
        p[f.name[0] - 'x'] = static_cast<float>(v);
      }
      const PointCloud2Field& x =
          *std::find_if(fields.begin(), fields.end(), [](const auto& f) { return f.name == "x"; });
      if (x.datatype >= 7 && coin(rng) == 1 && coin(rng) == 1) {
        Store(point + x.offset, x.datatype, std::numeric_limits<double>::quiet_NaN(),
              m.is_bigendian);
        p.setConstant(std::numeric_limits<float>::quiet_NaN());
      }
      e.points.push_back(p);
      if (with_colour) e.rgba.push_back(colour);
    }
  }
  m.data = e.bytes;
  return e;
}

TEST(DecodePointCloud2, ReadsEveryLayoutAnIndependentEncoderWrites) {
  std::mt19937 rng(2026);
  int nan_points = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Encoded e = RandomCloud(rng);
    const PointCloud cloud = DecodePointCloud2(e.message);
    ASSERT_EQ(cloud.width, e.message.width);
    ASSERT_EQ(cloud.height, e.message.height);
    ASSERT_EQ(cloud.points.size(), e.points.size());
    for (std::size_t i = 0; i < e.points.size(); ++i) {
      if (!IsValidPoint(e.points[i])) {
        ++nan_points;
        ASSERT_TRUE(cloud.points[i].array().isNaN().all()) << trial << " " << i;
        continue;
      }
      ASSERT_EQ(cloud.points[i], e.points[i]) << "trial " << trial << " point " << i;
    }
    ASSERT_EQ(cloud.rgba, e.rgba) << trial;
    ASSERT_EQ(cloud.fields.size(), e.message.fields.size());
    for (std::size_t f = 0; f < cloud.fields.size(); ++f) {
      ASSERT_EQ(cloud.fields[f].name, e.message.fields[f].name);
      ASSERT_EQ(cloud.fields[f].size_bytes, Size(e.message.fields[f].datatype));
    }
    ASSERT_FALSE(cloud.has_viewpoint);
    ValidatePointCloud(cloud);
  }
  EXPECT_GT(nan_points, 100);
}

TEST(DecodePointCloud2, PointsBeyondTheFloatRangeAreInvalid) {
  std::vector<std::uint8_t> bytes(24);
  const double xyz[3] = {1.0, 1e300, 2.0};
  std::memcpy(bytes.data(), xyz, 24);
  PointCloud2Message m;
  m.width = 1;
  m.fields = {{"x", 0, 8, 1}, {"y", 8, 8, 1}, {"z", 16, 8, 1}};
  m.point_step = 24;
  m.row_step = 24;
  m.data = bytes;
  const PointCloud cloud = DecodePointCloud2(m);
  EXPECT_FALSE(IsValidPoint(cloud.points[0]));
  EXPECT_TRUE(std::isnan(cloud.points[0].x()));
}

TEST(DecodePointCloud2, AnEmptyMessageIsAnEmptyCloud) {
  PointCloud2Message m;
  m.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
  m.point_step = 16;
  m.height = 1;
  m.width = 0;
  const PointCloud cloud = DecodePointCloud2(m);
  EXPECT_EQ(cloud.size(), 0u);
  EXPECT_EQ(cloud.width, 0u);
  EXPECT_EQ(cloud.height, 1u);
  ValidatePointCloud(cloud);
}

TEST(DecodePointCloud2, BadLayoutsFailNamingTheField) {
  std::vector<std::uint8_t> bytes(64);
  PointCloud2Message good;
  good.width = 2;
  good.height = 2;
  good.fields = {{"x", 0, 7, 1}, {"y", 4, 7, 1}, {"z", 8, 7, 1}};
  good.point_step = 16;
  good.row_step = 32;
  good.data = bytes;
  EXPECT_NO_THROW(DecodePointCloud2(good));

  auto with = [&](auto change) {
    PointCloud2Message m = good;
    change(m);
    return ThrownMessage([&] { DecodePointCloud2(m); });
  };
  EXPECT_EQ(with([](auto& m) { m.fields.pop_back(); }),
            "fields = 2: has no \"z\" field (a cloud needs x, y and z)");
  EXPECT_EQ(with([](auto& m) {
              m.fields.push_back({"y", 12, 7, 1});
            }),
            "fields[3].name = y: given twice (also fields[1])");
  EXPECT_EQ(with([](auto& m) { m.fields[1].datatype = 9; }),
            "fields[1].datatype = 9: must be a sensor_msgs/PointField type, 1-8 (field \"y\")");
  EXPECT_EQ(with([](auto& m) { m.fields[2].count = 0; }),
            "fields[2].count = 0: must be > 0 (field \"z\")");
  EXPECT_EQ(with([](auto& m) { m.fields[2].offset = 14; }),
            "fields[2].offset = 14: field \"z\" ends at byte 18, beyond point_step = 16");
  EXPECT_EQ(with([](auto& m) { m.fields[0].datatype = 8, m.fields[0].offset = 12; }),
            "fields[0].offset = 12: field \"x\" ends at byte 20, beyond point_step = 16");
  EXPECT_EQ(with([](auto& m) { m.row_step = 31; }),
            "row_step = 31: must be >= width * point_step = 32");
  EXPECT_EQ(with([&](auto& m) { m.data = std::span(bytes).first(63); }),
            "data.size() = 63: must be >= (height - 1) * row_step + width * point_step = 64 bytes");
  // Huge counts and offsets do not overflow the checks.
  EXPECT_EQ(with([](auto& m) { m.fields[0].count = 0xffffffffu; }),
            "fields[0].offset = 0: field \"x\" ends at byte 17179869180, beyond point_step = 16");
  EXPECT_EQ(with([](auto& m) {
              m.width = 0xffffffffu;
              m.row_step = 0xffffffffu;
            }),
            "row_step = 4294967295: must be >= width * point_step = 68719476720");
}

}  // namespace
}  // namespace foothold

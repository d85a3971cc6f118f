#include "foothold/io/depth_image.h"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "io/io_test_util.h"
#include "io/test_png.h"
#include "support/test_data.h"

namespace foothold {
namespace {

using test::ExpectParseError;

const PinholeIntrinsics kPrimeSense{525.0, 525.0, 319.5, 239.5};

TEST(PinholeIntrinsics, Validate) {
  EXPECT_NO_THROW(kPrimeSense.Validate());
  EXPECT_NO_THROW((PinholeIntrinsics{1, 1, -50, 1e4}).Validate());  // Any finite principal point.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  for (const PinholeIntrinsics& bad :
       {PinholeIntrinsics{0, 525, 0, 0}, PinholeIntrinsics{-1, 525, 0, 0},
        PinholeIntrinsics{inf, 525, 0, 0}, PinholeIntrinsics{525, 0, 0, 0},
        PinholeIntrinsics{525, nan, 0, 0}, PinholeIntrinsics{525, 525, nan, 0},
        PinholeIntrinsics{525, 525, 0, inf}}) {
    EXPECT_THROW(bad.Validate(), std::invalid_argument);
  }
  try {
    PinholeIntrinsics{525, -2, 0, 0}.Validate();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "PinholeIntrinsics.fy = -2: must be finite and > 0 (pixels)");
  }
}

TEST(ReadDepthPng, DecodesSixteenBitSamples) {
  const std::vector<std::uint16_t> depth = {0, 1, 255, 256, 1000, 65535};
  const DepthImage image = ReadDepthPng(test::EncodeDepthPng(3, 2, depth), "mem.png");
  EXPECT_EQ(image.width, 3u);
  EXPECT_EQ(image.height, 2u);
  EXPECT_EQ(image.depth, depth);
}

TEST(DepthImageToCloud, MatchesTheFormulaOnEveryPixel) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 20; ++trial) {
    const std::uint32_t w = 1 + rng() % 80;
    const std::uint32_t h = 1 + rng() % 60;
    std::vector<std::uint16_t> depth(std::size_t{w} * h);
    for (std::uint16_t& d : depth) {
      const unsigned pick = rng() % 10;
      d = pick < 2 ? 0 : pick == 2 ? kSaturatedDepth : static_cast<std::uint16_t>(rng());
    }
    const PinholeIntrinsics k{300.0 + rng() % 300, 300.0 + rng() % 300, 0.5 * w + rng() % 7,
                              0.5 * h - rng() % 7};
    const double scale = trial % 2 ? 5000.0 : 1000.0;
    const DepthImage image = ReadDepthPng(test::EncodeDepthPng(w, h, depth), "mem.png");
    const PointCloud c = DepthImageToCloud(image, k, scale);
    ASSERT_EQ(c.size(), depth.size());
    EXPECT_EQ(c.width, w);
    EXPECT_EQ(c.height, h);
    EXPECT_EQ(c.IsOrganized(), h > 1);
    EXPECT_FALSE(c.has_viewpoint);
    std::size_t valid = 0;
    for (std::uint32_t v = 0; v < h; ++v) {
      for (std::uint32_t u = 0; u < w; ++u) {
        const std::size_t i = std::size_t{v} * w + u;
        const Eigen::Vector3f& p = c.points[i];
        if (depth[i] == 0 || depth[i] == kSaturatedDepth) {
          ASSERT_TRUE(p.array().isNaN().all());
          continue;
        }
        ++valid;
        const double z = depth[i] / scale;
        ASSERT_EQ(p.z(), static_cast<float>(z));
        ASSERT_EQ(p.x(), static_cast<float>((u - k.cx) * z / k.fx));
        ASSERT_EQ(p.y(), static_cast<float>((v - k.cy) * z / k.fy));
        // Projecting back lands on the pixel (x right, y down, z forward).
        ASSERT_NEAR(k.fx * p.x() / p.z() + k.cx, u, 1e-3);
        ASSERT_NEAR(k.fy * p.y() / p.z() + k.cy, v, 1e-3);
      }
    }
    EXPECT_EQ(CountValidPoints(c), valid);
  }
}

TEST(DepthImageToCloud, RejectsBadArguments) {
  const DepthImage image{2, 1, {1, 2}};
  EXPECT_THROW(DepthImageToCloud(image, PinholeIntrinsics{0, 1, 0, 0}, 1000),
               std::invalid_argument);
  EXPECT_THROW(DepthImageToCloud(image, kPrimeSense, 0), std::invalid_argument);
  EXPECT_THROW(DepthImageToCloud(image, kPrimeSense, -5000), std::invalid_argument);
  EXPECT_THROW(DepthImageToCloud(image, kPrimeSense, std::nan("")), std::invalid_argument);
  EXPECT_THROW(DepthImageToCloud(DepthImage{2, 2, {1, 2}}, kPrimeSense, 1000),
               std::invalid_argument);
  EXPECT_EQ(DepthImageToCloud(DepthImage{}, kPrimeSense, 1000).size(), 0u);
}

TEST(ReadDepthPngErrors, NotADepthPng) {
  ExpectParseError([] { ReadDepthPng(test::Bytes("P5 640 480"), "mem.png"); },
                   {"mem.png", "not a PNG file"});
  ExpectParseError([] { ReadDepthPng(test::Bytes(""), "mem.png"); }, {"not a PNG file"});
  const std::vector<std::uint8_t> gray8(12, 7);
  ExpectParseError([&] { ReadDepthPng(test::EncodePng(4, 3, 8, 0, gray8), "mem.png"); },
                   {"mem.png", "must be a 16-bit grayscale PNG", "8-bit grayscale"});
  const std::vector<std::uint8_t> rgb16(4 * 3 * 6, 7);
  ExpectParseError([&] { ReadDepthPng(test::EncodePng(4, 3, 16, 2, rgb16), "mem.png"); },
                   {"16-bit RGB"});
}

TEST(ReadDepthPngErrors, TruncatedAndCorrupt) {
  std::vector<std::uint16_t> depth(64 * 48);
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<std::uint16_t>(i * 37);
  const std::vector<std::byte> good = test::EncodeDepthPng(64, 48, depth);
  for (std::size_t n = 8; n < good.size(); n += 97) {
    const std::vector<std::byte> cut(good.begin(), good.begin() + static_cast<long>(n));
    ExpectParseError([&] { ReadDepthPng(cut, "mem.png"); }, {"mem.png: "});
  }
  std::vector<std::byte> bad = good;
  bad[40] ^= std::byte{0x55};  // Inside IDAT: CRC mismatch.
  ExpectParseError([&] { ReadDepthPng(bad, "mem.png"); }, {"mem.png: corrupt PNG"});
  bad = good;
  bad[29] ^= std::byte{0x01};  // IHDR CRC.
  ExpectParseError([&] { ReadDepthPng(bad, "mem.png"); }, {"corrupt PNG header"});
}

TEST(ReadDepthPngErrors, HugeDimensionsInATinyFile) {
  // A 60000 x 60000 header over a few bytes of data is refused before allocating.
  std::vector<std::byte> png = test::EncodePng(60000, 1, 16, 0, std::vector<std::uint8_t>(120000));
  // Patch the height (IHDR data starts at byte 16; height at 20) and fix the CRC.
  std::vector<std::uint8_t> raw(png.size());
  for (std::size_t i = 0; i < png.size(); ++i) raw[i] = static_cast<std::uint8_t>(png[i]);
  raw[22] = 0xEA;  // height 60000 = 0x0000EA60
  raw[23] = 0x60;
  std::vector<std::uint8_t> ihdr(raw.begin() + 12, raw.begin() + 29);
  const std::uint32_t crc = test::Crc32(ihdr, 0);
  for (int k = 0; k < 4; ++k)
    raw[29 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(crc >> (24 - 8 * k));
  raw.resize(200);
  std::vector<std::byte> tiny(raw.size());
  for (std::size_t i = 0; i < raw.size(); ++i) tiny[i] = static_cast<std::byte>(raw[i]);
  ExpectParseError([&] { ReadDepthPng(tiny, "mem.png"); }, {"mem.png", "exceed the limit"});
  raw[22] = 0x00;
  raw[23] = 0x10;  // 60000 x 16: within the pixel limit, but not storable in 200 bytes.
  ihdr.assign(raw.begin() + 12, raw.begin() + 29);
  const std::uint32_t crc2 = test::Crc32(ihdr, 0);
  for (int k = 0; k < 4; ++k)
    raw[29 + static_cast<std::size_t>(k)] = static_cast<std::uint8_t>(crc2 >> (24 - 8 * k));
  for (std::size_t i = 0; i < raw.size(); ++i) tiny[i] = static_cast<std::byte>(raw[i]);
  ExpectParseError([&] { ReadDepthPng(tiny, "mem.png"); }, {"cannot be stored in 200 bytes"});
}

TEST(ReadDepthPngErrors, MissingFile) {
  ExpectParseError([] { ReadDepthPng(std::filesystem::path("/nonexistent/d.png")); },
                   {"/nonexistent/d.png", "no such file"});
}

TEST(ReadDepthPngReal, TumDepth) {
  FOOTHOLD_REAL_DATA_FILE(path, "TUM_depth.png");
  const DepthImage image = ReadDepthPng(path);
  EXPECT_EQ(image.width, 640u);
  EXPECT_EQ(image.height, 480u);
  const PointCloud c = DepthImageToCloud(image, kPrimeSense, 5000.0);
  EXPECT_EQ(c.width, 640u);
  EXPECT_EQ(c.height, 480u);
  EXPECT_EQ(CountValidPoints(c), 248250u);
  const Eigen::AlignedBox3f box = ValidBounds(c);
  EXPECT_GT(box.min().z(), 0.3f);   // The Kinect's near limit is about 0.5 m.
  EXPECT_LT(box.max().z(), 13.2f);  // 65534 / 5000 m.
  // Frame check on real data: rows below the principal point are below the camera (y down).
  std::size_t below = 0;
  std::size_t bottom = 0;
  for (std::size_t i = 400 * 640; i < c.size(); ++i) {
    if (!IsValidPoint(c.points[i])) continue;
    ++bottom;
    below += c.points[i].y() > 0 ? 1 : 0;
  }
  EXPECT_GT(bottom, 0u);
  EXPECT_EQ(below, bottom);
  // TUM's own freiburg3 intrinsics give the same valid set.
  EXPECT_EQ(CountValidPoints(DepthImageToCloud(image, {535.4, 539.2, 320.1, 247.6}, 5000.0)),
            248250u);
}

}  // namespace
}  // namespace foothold

// Hostile input: every truncation and thousands of random byte mutations of small valid files of
// each format must either read or throw foothold::ParseError; never crash, hang, or throw
// anything else (run under AddressSanitizer + UBSan, this is a small deterministic fuzzer).
#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "foothold/io/depth_image.h"
#include "foothold/io/pcd.h"
#include "foothold/io/ply.h"
#include "io/cloud_round_trip.h"
#include "io/io_test_util.h"
#include "io/test_png.h"

namespace foothold {
namespace {

using Reader = std::function<void(const std::vector<std::byte>&)>;

/// Reads `data`; returns true on success, false on ParseError; fails the test on anything else.
bool ReadsOrRejects(const Reader& read, const std::vector<std::byte>& data) {
  try {
    read(data);
    return true;
  } catch (const ParseError& e) {
    EXPECT_NE(std::string(e.what()).find("mem"), std::string::npos) << e.what();
    return false;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "unexpected exception: " << e.what();
    return false;
  }
}

void Hammer(const Reader& read, const std::vector<std::byte>& good, std::uint32_t seed) {
  ASSERT_TRUE(ReadsOrRejects(read, good));
  std::size_t rejected = 0;
  for (std::size_t n = 0; n < good.size(); ++n) {
    const std::vector<std::byte> cut(good.begin(), good.begin() + static_cast<long>(n));
    rejected += ReadsOrRejects(read, cut) ? 0 : 1;
  }
  EXPECT_GT(rejected, 0u);
  std::mt19937 rng(seed);
  const std::byte interesting[] = {std::byte{'\n'}, std::byte{' '}, std::byte{'0'},
                                   std::byte{'9'},  std::byte{'-'}, std::byte{0},
                                   std::byte{0xff}, std::byte{0x80}};
  for (int trial = 0; trial < 3000; ++trial) {
    std::vector<std::byte> bad = good;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits; ++e) {
      std::byte& b = bad[rng() % bad.size()];
      b = (rng() % 2) ? interesting[rng() % 8] : static_cast<std::byte>(rng() & 0xff);
    }
    ReadsOrRejects(read, bad);
  }
}

std::string PcdHeader(const std::string& data, std::uint32_t n) {
  return "VERSION 0.7\nFIELDS x y z rgb _ n\nSIZE 4 4 8 4 1 2\nTYPE F F F F U I\nCOUNT 1 1 1 1 3 "
         "2\n"
         "WIDTH " +
         std::to_string(n) + "\nHEIGHT 1\nVIEWPOINT 1 2 3 1 0 0 0\nPOINTS " + std::to_string(n) +
         "\nDATA " + data + "\n";
}

const Reader kPcd = [](const std::vector<std::byte>& d) { ReadPcd(d, "mem.pcd"); };
const Reader kPly = [](const std::vector<std::byte>& d) { ReadPly(d, "mem.ply"); };
const Reader kPng = [](const std::vector<std::byte>& d) { ReadDepthPng(d, "mem.png"); };

TEST(HostileInput, PcdAscii) {
  Hammer(
      kPcd,
      test::Bytes(PcdHeader("ascii", 3) + "1 2 3 4 0 0 0 -1 1\nnan 0.5 -2e-3 4278190080 1 2 3 4 5\n"
                                          "0 0 1e10 0 9 9 9 0 0\n"),
      1);
}

TEST(HostileInput, PcdBinary) {
  std::vector<std::byte> d = test::Bytes(PcdHeader("binary", 4));
  for (int i = 0; i < 4; ++i) {
    test::AppendValue(&d, 0.5f * i);
    test::AppendValue(&d, -1.0f);
    test::AppendValue(&d, 1e-3 * i);
    test::AppendValue(&d, std::uint32_t{0xff00ff00u});
    for (int k = 0; k < 3; ++k) test::AppendValue(&d, std::uint8_t{1});
    for (int k = 0; k < 2; ++k) test::AppendValue(&d, std::int16_t{-2});
  }
  Hammer(kPcd, d, 2);
}

TEST(HostileInput, PcdBinaryCompressed) {
  std::vector<std::byte> raw;
  const std::uint32_t n = 6;
  for (std::uint32_t i = 0; i < n; ++i) test::AppendValue(&raw, 0.5f * i);
  for (std::uint32_t i = 0; i < n; ++i) test::AppendValue(&raw, -1.0f);
  for (std::uint32_t i = 0; i < n; ++i) test::AppendValue(&raw, 2.0);
  for (std::uint32_t i = 0; i < n; ++i) test::AppendValue(&raw, std::uint32_t{7});
  for (std::uint32_t i = 0; i < 3 * n; ++i) test::AppendValue(&raw, std::uint8_t{1});
  for (std::uint32_t i = 0; i < 2 * n; ++i) test::AppendValue(&raw, std::int16_t{0});
  const std::vector<std::byte> block = test::LzfCompressReference(raw);
  std::vector<std::byte> d = test::Bytes(PcdHeader("binary_compressed", n));
  test::AppendValue(&d, static_cast<std::uint32_t>(block.size()));
  test::AppendValue(&d, static_cast<std::uint32_t>(raw.size()));
  d.insert(d.end(), block.begin(), block.end());
  Hammer(kPcd, d, 3);
}

TEST(HostileInput, PlyAscii) {
  Hammer(kPly,
         test::Bytes("ply\nformat ascii 1.0\nelement c 1\nproperty list uchar int v\n"
                     "element vertex 3\nproperty float x\nproperty double y\n"
                     "property list uchar short l\nproperty float z\nproperty uchar red\n"
                     "property uchar green\nproperty uchar blue\nend_header\n"
                     "2 1 2\n1 2 0 3 1 2 3\n-1 nan 1 5 1e-3 0 0 0\n4 5 2 1 1 6 9 9 9\n"),
         4);
}

TEST(HostileInput, PlyBinary) {
  for (bool big : {false, true}) {
    std::vector<std::byte> d = test::Bytes(
        std::string("ply\nformat ") + (big ? "binary_big_endian" : "binary_little_endian") +
        " 1.0\nobj_info num_cols 2\nobj_info num_rows 2\nelement c 1\nproperty list uchar int v\n"
        "element vertex 4\nproperty float x\nproperty double y\nproperty list uchar short l\n"
        "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n");
    test::AppendValue(&d, std::uint8_t{1}, big);
    test::AppendValue(&d, std::int32_t{5}, big);
    for (int i = 0; i < 4; ++i) {
      test::AppendValue(&d, 1.0f * i, big);
      test::AppendValue(&d, -2.0, big);
      test::AppendValue(&d, std::uint8_t(i % 2), big);
      if (i % 2) test::AppendValue(&d, std::int16_t{3}, big);
      test::AppendValue(&d, 0.25f, big);
    }
    test::AppendValue(&d, std::uint8_t{3}, big);
    for (int k = 0; k < 3; ++k) test::AppendValue(&d, std::int32_t(k), big);
    Hammer(kPly, d, big ? 5 : 6);
  }
  Hammer(kPly, EncodePly(test::RandomCloud(3, 2, true, 1)), 7);
}

TEST(HostileInput, DepthPng) {
  std::vector<std::uint16_t> depth(12);
  for (std::size_t i = 0; i < depth.size(); ++i) depth[i] = static_cast<std::uint16_t>(i * 5000);
  Hammer(kPng, test::EncodeDepthPng(4, 3, depth), 8);
}

}  // namespace
}  // namespace foothold

#include "foothold/io/ply.h"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "foothold/io/read_limits.h"
#include "io/cloud_round_trip.h"
#include "io/io_test_util.h"
#include "support/test_data.h"

namespace foothold {
namespace {

using test::AppendValue;
using test::Bytes;
using test::ExpectParseError;

const float kNaN = std::numeric_limits<float>::quiet_NaN();

void ExpectFails(const std::vector<std::byte>& data, const std::vector<std::string>& parts) {
  std::vector<std::string> all = parts;
  all.insert(all.begin(), "mem.ply");
  ExpectParseError([&] { ReadPly(data, "mem.ply"); }, all);
}
void ExpectFails(const std::string& text, const std::vector<std::string>& parts) {
  ExpectFails(Bytes(text), parts);
}

// --- ascii -------------------------------------------------------------------------------------

TEST(ReadPlyAscii, VertexWithOtherPropertiesListsAndFaces) {
  const std::string text =
      "ply\nformat ascii 1.0\ncomment made by hand\nobj_info anything at all\n"
      "element vertex 3\nproperty double nx\nproperty float z\nproperty list uchar int idx\n"
      "property float x\nproperty uchar intensity\nproperty float y\n"
      "element face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0.5 3 2 7 8 1 255 2\n"
      "\n"
      "1e-3 nan 0 -1.5 0 +2.25\n"
      "0 1e-3 1 9 0.1 17 -0\n"
      "3 0 1 2\n";
  const PointCloud c = ReadPly(Bytes(text), "mem.ply");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.width, 3u);
  EXPECT_EQ(c.height, 1u);
  EXPECT_EQ(c.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(c.points[1].x(), -1.5f);
  EXPECT_EQ(c.points[1].y(), 2.25f);
  EXPECT_TRUE(std::isnan(c.points[1].z()));
  EXPECT_EQ(c.points[2], Eigen::Vector3f(0.1f, -0.0f, 1e-3f));
  EXPECT_FALSE(c.has_viewpoint);
  EXPECT_FALSE(c.HasColour());
  ASSERT_EQ(c.fields.size(), 6u);
  EXPECT_EQ(c.fields[0].name, "nx");
  EXPECT_EQ(c.fields[0].size_bytes, 8);
  EXPECT_EQ(c.fields[2].name, "idx");
  EXPECT_EQ(c.fields[2].count, 0);  // A list.
  EXPECT_EQ(c.fields[4].type, 'U');
}

TEST(ReadPlyAscii, ColourAndElementsBeforeVertex) {
  const std::string text =
      "ply\r\nformat ascii 1.0\r\nelement camera 1\r\nproperty float view_px\r\n"
      "element vertex 2\r\nproperty float x\r\nproperty float y\r\nproperty float z\r\n"
      "property uchar red\r\nproperty uchar green\r\nproperty uchar blue\r\nend_header\r\n"
      "42\r\n1 2 3 255 128 0\r\n4 5 6 1 2 3\r\n";
  const PointCloud c = ReadPly(Bytes(text), "mem.ply");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[1], Eigen::Vector3f(4, 5, 6));
  ASSERT_TRUE(c.HasColour());
  EXPECT_EQ(c.rgba[0], 0xFFFF8000u);  // Alpha 255 when absent.
  EXPECT_EQ(c.rgba[1], 0xFF010203u);
}

// --- binary ------------------------------------------------------------------------------------

/// The same vertices as binary PLY in the given byte order: an element before the vertex element
/// (with a list), double z x y in odd order, a short, rgba uchar colour, then faces.
std::vector<std::byte> BinaryPly(bool big, bool vertex_list) {
  std::string header = std::string("ply\nformat ") +
                       (big ? "binary_big_endian" : "binary_little_endian") +
                       " 1.0\nelement material 2\nproperty uchar id\nproperty list uint short "
                       "bits\nelement vertex 3\nproperty double z\nproperty short s\n";
  if (vertex_list) header += "property list uchar float extra\n";
  header +=
      "property uchar red\nproperty uchar green\nproperty uchar blue\nproperty uchar alpha\n"
      "property double x\nproperty float y\nelement face 1\n"
      "property list uchar int vertex_indices\nend_header\n";
  std::vector<std::byte> d = Bytes(header);
  for (int m = 0; m < 2; ++m) {
    AppendValue(&d, std::uint8_t{7}, big);
    AppendValue(&d, std::uint32_t(m + 1), big);
    for (int k = 0; k <= m; ++k) AppendValue(&d, std::int16_t(-k), big);
  }
  const double zs[3] = {3.0, -1e-3, 0.0};
  const double xs[3] = {1.0, 1e30, -2.5};
  const float ys[3] = {2.0f, kNaN, 0.125f};
  for (int i = 0; i < 3; ++i) {
    AppendValue(&d, zs[i], big);
    AppendValue(&d, std::int16_t(-100 * i), big);
    if (vertex_list) {
      AppendValue(&d, std::uint8_t(i), big);
      for (int k = 0; k < i; ++k) AppendValue(&d, 1.5f, big);
    }
    for (int k = 0; k < 4; ++k) AppendValue(&d, std::uint8_t(16 * i + k), big);
    AppendValue(&d, xs[i], big);
    AppendValue(&d, ys[i], big);
  }
  AppendValue(&d, std::uint8_t{3}, big);
  for (int k = 0; k < 3; ++k) AppendValue(&d, std::int32_t(k), big);
  return d;
}

void ExpectBinaryPlyContent(const PointCloud& c) {
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(c.points[1].x(), static_cast<float>(1e30));
  EXPECT_TRUE(std::isnan(c.points[1].y()));
  EXPECT_EQ(c.points[1].z(), static_cast<float>(-1e-3));
  EXPECT_EQ(c.points[2], Eigen::Vector3f(-2.5f, 0.125f, 0));
  ASSERT_EQ(c.rgba.size(), 3u);
  EXPECT_EQ(c.rgba[0], 0x03000102u);  // alpha 3, red 0, green 1, blue 2.
  EXPECT_EQ(c.rgba[2], 0x23202122u);
}

TEST(ReadPlyBinary, LittleEndian) {
  ExpectBinaryPlyContent(ReadPly(BinaryPly(false, false), "mem.ply"));
}

TEST(ReadPlyBinary, BigEndian) {
  ExpectBinaryPlyContent(ReadPly(BinaryPly(true, false), "mem.ply"));
}

TEST(ReadPlyBinary, VertexWithListProperty) {
  ExpectBinaryPlyContent(ReadPly(BinaryPly(false, true), "mem.ply"));
  ExpectBinaryPlyContent(ReadPly(BinaryPly(true, true), "mem.ply"));
}

TEST(ReadPlyBinary, TrailingFacesMayBeTruncated) {
  // Elements after the vertex element are not read.
  std::vector<std::byte> d = BinaryPly(false, false);
  d.resize(d.size() - 6);
  ExpectBinaryPlyContent(ReadPly(d, "mem.ply"));
}

TEST(ReadPlyBinary, OrganizedByObjInfo) {
  std::vector<std::byte> d = Bytes(
      "ply\nformat binary_little_endian 1.0\nobj_info num_cols 2\nobj_info num_rows 3\n"
      "element vertex 6\nproperty float x\nproperty float y\nproperty float z\nend_header\n");
  for (int i = 0; i < 18; ++i) AppendValue(&d, static_cast<float>(i));
  const PointCloud c = ReadPly(d, "mem.ply");
  EXPECT_EQ(c.width, 2u);
  EXPECT_EQ(c.height, 3u);
  EXPECT_EQ(c.points[5], Eigen::Vector3f(15, 16, 17));
  // A grid that does not match the vertex count is ignored.
  std::vector<std::byte> e = d;
  const std::string text(reinterpret_cast<const char*>(e.data()), e.size());
  e[text.find("num_rows 3") + 9] = std::byte{'4'};
  const PointCloud u = ReadPly(e, "mem.ply");
  EXPECT_EQ(u.width, 6u);
  EXPECT_EQ(u.height, 1u);
}

// --- errors ------------------------------------------------------------------------------------

const std::string kXyz = "property float x\nproperty float y\nproperty float z\n";

TEST(ReadPlyErrors, BadHeaders) {
  ExpectFails("plyx\nformat ascii 1.0\n", {":1:", "not a PLY file"});
  ExpectFails("", {":1:", "not a PLY file"});
  ExpectFails("ply\nformat text 1.0\nend_header\n", {":2:", "unknown format 'text'"});
  ExpectFails("ply\nformat ascii 2.0\nend_header\n", {":2:", "unsupported version '2.0'"});
  ExpectFails("ply\nformat ascii\nend_header\n", {"format needs a type and a version"});
  ExpectFails("ply\nformat ascii 1.0\nformat ascii 1.0\n", {":3:", "format repeated"});
  ExpectFails("ply\nelement vertex 1\n" + kXyz + "end_header\n0 0 0\n",
              {"the header has no format line"});
  ExpectFails("ply\nformat ascii 1.0\nproperty float x\nend_header\n",
              {":3:", "property before any element"});
  ExpectFails("ply\nformat ascii 1.0\nelement vertex 1\nproperty float128 x\n",
              {":4:", "unknown property type 'float128'"});
  ExpectFails("ply\nformat ascii 1.0\nelement vertex 1\nproperty list float int x\n",
              {"list count type 'float' is not an integer"});
  ExpectFails("ply\nformat ascii 1.0\nelement vertex 1\nproperty float\n",
              {"property needs 'TYPE NAME'"});
  ExpectFails("ply\nformat ascii 1.0\nelement vertex -1\n", {"element count '-1'"});
  ExpectFails("ply\nformat ascii 1.0\nelement vertex\n", {"element needs a name and a count"});
  ExpectFails("ply\nformat ascii 1.0\nbogus line\nend_header\n",
              {":3:", "unknown header keyword 'bogus'"});
  ExpectFails("ply\nformat ascii 1.0\nelement vertex 1\n", {"the file ends before end_header"});
  ExpectFails("ply\nformat ascii 1.0\nelement face 1\nproperty list uchar int v\nend_header\n",
              {":5:", "no vertex element"});
  ExpectFails(
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
      "end_header\n0 0\n",
      {":3:", "no property z"});
  ExpectFails("ply\nformat ascii 1.0\nelement vertex 1\nproperty list uchar float x\n" + kXyz +
                  "end_header\n",
              {"vertex property x is a list"});
  ExpectFails("ply\nformat ascii 1.0\nelement vertex 1\n" + kXyz + "property float x\nend_header\n",
              {"vertex property x appears twice"});
  ExpectFails("ply\nformat binary_little_endian 1.0\nelement vertex " +
                  std::to_string(kMaxCloudPoints + 1) + "\n" + kXyz + "end_header\n",
              {":3:", "exceeds the limit"});
  std::string many = "ply\nformat ascii 1.0\nelement vertex 1\n";
  for (std::size_t i = 0; i <= kMaxCloudFields; ++i)
    many += "property float p" + std::to_string(i) + "\n";
  ExpectFails(many, {"properties (the limit)"});
}

TEST(ReadPlyErrors, AsciiData) {
  const std::string h = "ply\nformat ascii 1.0\nelement vertex 2\n" + kXyz + "end_header\n";
  ExpectFails(h + "1 2 3\n", {":8:", "ascii data ends in element vertex after 1 of 2"});
  ExpectFails(h + "1 2 3\n4 5\n", {":9:", "the line ends before vertex property z"});
  ExpectFails(h + "1 2 3 4\n4 5 6\n", {":8:", "4 values, the vertex properties take 3"});
  ExpectFails(h + "1 2 x\n4 5 6\n", {":8:", "vertex property z value 'x' is not a float"});
  ExpectFails(h + "1 2 1e39\n4 5 6\n", {"value '1e39'"});
  const std::string lh = "ply\nformat ascii 1.0\nelement vertex 1\n" + kXyz +
                         "property list uchar int v\nend_header\n";
  ExpectFails(lh + "1 2 3 4 0 0\n", {"list v declares 4 items, the line has 2"});
  ExpectFails(lh + "1 2 3 -1\n", {"list length '-1' of v"});
  ExpectFails(lh + "1 2 3 2 0 0.5\n", {"list v item '0.5' is not a int number"});
  const std::string ch =
      "ply\nformat ascii 1.0\nelement vertex 1\n" + kXyz +
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  ExpectFails(ch + "1 2 3 256 0 0\n", {"vertex property red value '256' is not a uchar"});
  const std::string dh =
      "ply\nformat ascii 1.0\nelement vertex 1\nproperty double x\n"
      "property double y\nproperty double z\nend_header\n";
  ExpectFails(dh + "1 2 1e300\n", {"value '1e300' is beyond the float range"});
  ExpectFails("ply\nformat ascii 1.0\nelement cam 2\nproperty float a\nelement vertex 1\n" + kXyz +
                  "end_header\n1\n",
              {"ascii data ends in element cam after 1 of 2"});
}

TEST(ReadPlyErrors, BinaryData) {
  for (bool list : {false, true}) {
    SCOPED_TRACE(list);
    const std::vector<std::byte> good = BinaryPly(false, list);
    const std::string text(reinterpret_cast<const char*>(good.data()), good.size());
    const std::size_t data = text.find("end_header\n") + 11;
    // Truncated inside the vertices: the fixed layout fails before decoding, lists on the walk.
    std::vector<std::byte> d(good.begin(), good.begin() + static_cast<long>(data + 30));
    ExpectFails(d, {"mem.ply: byte", "remain"});
    // Truncated inside the material element before the vertices.
    d.assign(good.begin(), good.begin() + static_cast<long>(data + 13));
    ExpectFails(d, {"element material property bits"});
  }
  std::vector<std::byte> d = Bytes(
      "ply\nformat binary_little_endian 1.0\nelement m 1\n"
      "property list char int v\nelement vertex 0\n" +
      kXyz + "end_header\n");
  AppendValue(&d, std::int8_t{-3});
  ExpectFails(d, {"negative list length"});
  d = Bytes(
      "ply\nformat binary_big_endian 1.0\nelement vertex 1\nproperty double x\n"
      "property double y\nproperty double z\nend_header\n");
  for (double v : {0.0, -1e300, 0.0}) AppendValue(&d, v, true);
  ExpectFails(d, {"vertex 0 y is beyond the float range"});
  d = Bytes(
      "ply\nformat binary_little_endian 1.0\nelement f 99999999999999\n"
      "property list uchar int v\nelement vertex 1\n" +
      kXyz + "end_header\n");
  for (int i = 0; i < 100; ++i) AppendValue(&d, std::uint8_t{0});  // Many empty lists, then end.
  ExpectFails(d, {"remain"});
}

TEST(ReadPlyErrors, GarbageAndMissingFile) {
  std::string garbage = "ply\n";
  for (int i = 0; i < 3000; ++i) garbage += static_cast<char>((i * 7919) % 251);
  ExpectParseError([&] { ReadPly(Bytes(garbage), "mem.ply"); }, {"mem.ply:"});
  ExpectParseError([] { ReadPly(std::filesystem::path("/nonexistent/x.ply")); },
                   {"/nonexistent/x.ply", "no such file"});
}

// --- writing -----------------------------------------------------------------------------------

TEST(WritePly, BinaryRoundTripsAreBitIdentical) {
  const std::filesystem::path dir = test::MakeTempDir("ply_writer");
  for (PlyFormat format : {PlyFormat::kBinaryLittleEndian, PlyFormat::kBinaryBigEndian}) {
    for (std::uint32_t seed = 0; seed < 6; ++seed) {
      const bool organized = seed % 2 == 0;
      const PointCloud in =
          test::RandomCloud(organized ? 13 : 200, organized ? 7 : 1, seed < 3, seed);
      const std::filesystem::path path = dir / ("c" + std::to_string(seed) + ".ply");
      WritePly(in, path, format);
      const PointCloud out = ReadPly(path);
      EXPECT_TRUE(test::SamePointsBitwise(in, out)) << "seed " << seed;
      EXPECT_FALSE(out.has_viewpoint);
    }
  }
  std::filesystem::remove_all(dir);
}

TEST(WritePly, AsciiRoundTripKeepsEveryFloat) {
  const PointCloud in = test::RandomCloud(40, 25, true, 5);
  const PointCloud out = ReadPly(EncodePly(in, PlyFormat::kAscii), "mem.ply");
  ASSERT_EQ(out.size(), in.size());
  EXPECT_EQ(out.width, 40u);
  EXPECT_EQ(out.height, 25u);
  EXPECT_EQ(out.rgba, in.rgba);
  for (std::size_t i = 0; i < in.size(); ++i) {
    for (int a = 0; a < 3; ++a) {
      // Shortest round-trip text: finite values and infinities exact, NaN stays NaN.
      ASSERT_TRUE(test::SameFloat(in.points[i](a), out.points[i](a))) << i << " " << a;
    }
  }
}

TEST(WritePly, EmptyAndInvalidClouds) {
  const PointCloud empty = ReadPly(EncodePly(PointCloud{}), "mem.ply");
  EXPECT_EQ(empty.size(), 0u);
  PointCloud bad = test::RandomCloud(2, 2, false, 0);
  bad.height = 3;
  EXPECT_THROW(EncodePly(bad), std::invalid_argument);
}

}  // namespace
}  // namespace foothold

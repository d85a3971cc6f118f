#include "foothold/io/pcd.h"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "foothold/io/read_limits.h"
#include "io/io_test_util.h"
#include "support/test_data.h"

namespace foothold {
namespace {

using test::AppendValue;
using test::Bytes;
using test::ExpectParseError;

PointCloud Parse(const std::string& text) { return ReadPcd(Bytes(text), "mem.pcd"); }

void ExpectFails(const std::string& text, const std::vector<std::string>& parts) {
  std::vector<std::string> all = parts;
  all.insert(all.begin(), "mem.pcd");
  ExpectParseError([&] { Parse(text); }, all);
}

std::string Header(const std::string& fields, const std::string& size, const std::string& type,
                   const std::string& count, std::uint64_t width, std::uint64_t height,
                   const std::string& data, const std::string& extra = "") {
  return "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS " + fields + "\nSIZE " +
         size + "\nTYPE " + type + "\nCOUNT " + count + "\nWIDTH " + std::to_string(width) +
         "\nHEIGHT " + std::to_string(height) + "\n" + extra + "POINTS " +
         std::to_string(width * height) + "\nDATA " + data + "\n";
}

std::string XyzHeader(std::uint64_t n, const std::string& data) {
  return Header("x y z", "4 4 4", "F F F", "1 1 1", n, 1, data);
}

// --- ascii -------------------------------------------------------------------------------------

TEST(ReadPcdAscii, ParsesFloatsExactlyLikeFromChars) {
  const PointCloud c = Parse(XyzHeader(3, "ascii") + "1 2 3\n-1.5 nan 0\n1e-3 2.5e2 +4\n");
  ASSERT_EQ(c.size(), 3u);
  EXPECT_EQ(c.width, 3u);
  EXPECT_EQ(c.height, 1u);
  EXPECT_FALSE(c.IsOrganized());
  EXPECT_EQ(c.points[0], Eigen::Vector3f(1, 2, 3));
  EXPECT_EQ(c.points[1].x(), -1.5f);
  EXPECT_TRUE(std::isnan(c.points[1].y()));
  EXPECT_EQ(c.points[2], Eigen::Vector3f(1e-3f, 250.0f, 4.0f));
  EXPECT_FALSE(c.has_viewpoint);
  EXPECT_FALSE(c.HasColour());
  ASSERT_EQ(c.fields.size(), 3u);
  EXPECT_EQ(c.fields[2].name, "z");
  EXPECT_EQ(c.fields[2].type, 'F');
  EXPECT_EQ(c.fields[2].size_bytes, 4);
  EXPECT_EQ(c.fields[2].count, 1);
  EXPECT_EQ(CountValidPoints(c), 2u);
}

TEST(ReadPcdAscii, AnyFieldsTypesAndCounts) {
  // z before x, y as I2, an F8 normal with COUNT 3, a U1 label, rgb as PCL writes it (uint).
  const std::string h =
      Header("z normal y label rgb x", "4 8 2 1 4 8", "F F I U F F", "1 3 1 1 1 1", 2, 1, "ascii");
  const PointCloud c = Parse(h + "3.5 0 0 1 -7 255 4278190335 0.1\n-1 1e-300 1 0 12 0 1.5e10 -2\n");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[0], Eigen::Vector3f(0.1f, -7.0f, 3.5f));  // x F8 "0.1" rounds to 0.1f.
  EXPECT_EQ(c.points[1], Eigen::Vector3f(-2.0f, 12.0f, -1.0f));
  ASSERT_TRUE(c.HasColour());
  EXPECT_EQ(c.rgba[0], 4278190335u);                            // 0xFF0000FF
  EXPECT_EQ(c.rgba[1], std::bit_cast<std::uint32_t>(1.5e10f));  // A float rgb keeps its bits.
  ASSERT_EQ(c.fields.size(), 6u);
  EXPECT_EQ(c.fields[1].name, "normal");
  EXPECT_EQ(c.fields[1].count, 3);
  EXPECT_EQ(c.fields[1].size_bytes, 8);
  EXPECT_EQ(c.fields[3].type, 'U');
  EXPECT_EQ(c.fields[2].type, 'I');
}

TEST(ReadPcdAscii, OrganizedKeepsNaN) {
  const PointCloud c = Parse(Header("x y z", "4 4 4", "F F F", "1 1 1", 2, 2, "ascii") +
                             "0 0 1\nnan nan nan\n1 0 1\n1 1 NaN\n");
  EXPECT_TRUE(c.IsOrganized());
  EXPECT_EQ(c.width, 2u);
  EXPECT_EQ(c.height, 2u);
  ASSERT_EQ(c.size(), 4u);
  EXPECT_TRUE(std::isnan(c.points[1].x()));
  EXPECT_TRUE(std::isnan(c.points[3].z()));
  EXPECT_EQ(CountValidPoints(c), 2u);
}

TEST(ReadPcdAscii, CrlfCommentsBlankLinesAndOldVersion) {
  const std::string text =
      "# comment\r\nVERSION .7\r\nFIELDS x y z\r\n# another\r\nSIZE 4 4 4\r\nTYPE F F F\r\n"
      "WIDTH 2\r\nHEIGHT 1\r\nPOINTS 2\r\nDATA ascii\r\n\r\n1\t2  3\r\n\r\n4 5 6\r\nignored "
      "extra line\r\n";
  const PointCloud c = Parse(text);  // COUNT is optional (1).
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[1], Eigen::Vector3f(4, 5, 6));
}

TEST(ReadPcdAscii, ViewpointIsReadAndNormalized) {
  const PointCloud c = Parse(
      Header("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii", "VIEWPOINT 0.5 -1 2 0 2 0 0\n") +
      "1 1 1\n");
  EXPECT_TRUE(c.has_viewpoint);
  EXPECT_EQ(c.sensor_origin, Eigen::Vector3d(0.5, -1, 2));
  EXPECT_EQ(c.sensor_orientation.coeffs(), Eigen::Vector4d(1, 0, 0, 0));  // x y z w
}

TEST(ReadPcdAscii, EmptyCloud) {
  const PointCloud c = Parse(XyzHeader(0, "ascii"));
  EXPECT_EQ(c.size(), 0u);
  EXPECT_EQ(c.width, 0u);
  EXPECT_EQ(c.height, 1u);
}

TEST(ReadPcdAscii, TinyValuesUnderflowInsteadOfFailing) {
  const PointCloud c = Parse(XyzHeader(1, "ascii") + "1e-50 1e-40 -0\n");
  EXPECT_EQ(c.points[0].x(), 0.0f);
  EXPECT_EQ(c.points[0].y(), static_cast<float>(1e-40));
  EXPECT_TRUE(std::signbit(c.points[0].z()));
}

// --- binary ------------------------------------------------------------------------------------

TEST(ReadPcdBinary, MixedTypesPaddingAndTrailingBytes) {
  // Fields: y F8, _ (2 bytes padding), x I2, label U1 COUNT 3, z F4, rgba U4.
  const std::string h =
      Header("y _ x label z rgba", "8 1 2 1 4 4", "F U I U F U", "1 2 1 3 1 1", 2, 1, "binary");
  std::vector<std::byte> data = Bytes(h);
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 2; ++i) {
    AppendValue(&data, i == 0 ? 0.25 : -1e30);
    AppendValue(&data, std::uint8_t{9});
    AppendValue(&data, std::uint8_t{9});
    AppendValue(&data, static_cast<std::int16_t>(i == 0 ? -300 : 7));
    for (int k = 0; k < 3; ++k) AppendValue(&data, std::uint8_t{1});
    AppendValue(&data, i == 0 ? 2.5f : nan);
    AppendValue(&data, std::uint32_t{0x80402010u + static_cast<std::uint32_t>(i)});
  }
  for (int k = 0; k < 100; ++k) data.push_back(std::byte{0xAB});  // Trailing padding: ignored.
  const PointCloud c = ReadPcd(data, "mem.pcd");
  ASSERT_EQ(c.size(), 2u);
  EXPECT_EQ(c.points[0], Eigen::Vector3f(-300, 0.25f, 2.5f));
  EXPECT_EQ(c.points[1].x(), 7.0f);
  EXPECT_EQ(c.points[1].y(), static_cast<float>(-1e30));
  EXPECT_TRUE(std::isnan(c.points[1].z()));
  ASSERT_EQ(c.rgba.size(), 2u);
  EXPECT_EQ(c.rgba[1], 0x80402011u);
}

TEST(ReadPcdBinary, NaNPayloadIsKeptBitForBit) {
  std::vector<std::byte> data = Bytes(XyzHeader(1, "binary"));
  const std::uint32_t payload = 0x7fc12345u;
  for (int a = 0; a < 3; ++a) AppendValue(&data, payload);
  const PointCloud c = ReadPcd(data, "mem.pcd");
  EXPECT_EQ(std::bit_cast<std::uint32_t>(c.points[0].y()), payload);
}

/// A binary_compressed PCD of x y z F4 plus a U2 field, SoA-ordered and LZF-compressed.
std::vector<std::byte> CompressedPcd(const std::vector<Eigen::Vector3f>& points, std::uint32_t w,
                                     std::uint32_t h) {
  std::vector<std::byte> raw;
  for (int a = 0; a < 3; ++a) {
    for (const Eigen::Vector3f& p : points) AppendValue(&raw, p(a));
  }
  for (std::size_t i = 0; i < points.size(); ++i) AppendValue(&raw, static_cast<std::uint16_t>(i));
  const std::vector<std::byte> block = test::LzfCompressReference(raw);
  std::vector<std::byte> data =
      Bytes(Header("x y z ring", "4 4 4 2", "F F F U", "1 1 1 1", w, h, "binary_compressed"));
  AppendValue(&data, static_cast<std::uint32_t>(block.size()));
  AppendValue(&data, static_cast<std::uint32_t>(raw.size()));
  data.insert(data.end(), block.begin(), block.end());
  return data;
}

TEST(ReadPcdBinaryCompressed, ReadsFieldByFieldLayout) {
  std::vector<Eigen::Vector3f> points;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (int i = 0; i < 600; ++i) {
    points.emplace_back(i % 7 == 0 ? Eigen::Vector3f(nan, nan, nan)
                                   : Eigen::Vector3f(0.01f * i, -0.5f * (i % 30), 1.0f));
  }
  const PointCloud c = ReadPcd(CompressedPcd(points, 30, 20), "mem.pcd");
  ASSERT_EQ(c.size(), points.size());
  EXPECT_EQ(c.width, 30u);
  EXPECT_EQ(c.height, 20u);
  for (std::size_t i = 0; i < points.size(); ++i) {
    for (int a = 0; a < 3; ++a) ASSERT_TRUE(test::SameFloat(c.points[i](a), points[i](a))) << i;
  }
}

TEST(ReadPcdBinaryCompressed, EmptyCloud) {
  const PointCloud c = ReadPcd(CompressedPcd({}, 0, 1), "mem.pcd");
  EXPECT_EQ(c.size(), 0u);
}

// --- errors ------------------------------------------------------------------------------------

TEST(ReadPcdErrors, MissingCoordinateFields) {
  ExpectFails(Header("x y", "4 4", "F F", "1 1", 1, 1, "ascii") + "1 2\n", {":3:", "no field z"});
  ExpectFails(Header("a y z", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii") + "1 2 3\n",
              {"no field x"});
  ExpectFails(Header("x y z x", "4 4 4 4", "F F F F", "1 1 1 1", 1, 1, "ascii"),
              {"field x appears twice"});
  ExpectFails(Header("x y z", "4 4 4", "F F F", "2 1 1", 1, 1, "ascii"),
              {":6:", "field x has COUNT 2"});
}

TEST(ReadPcdErrors, LyingHeader) {
  std::string lying = XyzHeader(4, "ascii");
  lying.replace(lying.find("POINTS 4"), 8, "POINTS 5");
  ExpectFails(lying, {":9:", "POINTS 5 but WIDTH * HEIGHT = 4 * 1 = 4"});
  ExpectFails(XyzHeader(3, "ascii") + "1 2 3\n4 5 6\n",
              {"ascii data ends after 2 points", "declares 3"});
  std::vector<std::byte> binary = Bytes(XyzHeader(2, "binary"));
  for (int k = 0; k < 20; ++k) AppendValue(&binary, 1.0f);  // 20 of 24 bytes.
  binary.resize(binary.size() - 60);
  ExpectParseError([&] { ReadPcd(binary, "mem.pcd"); },
                   {"mem.pcd: byte", "binary data ends after 20 bytes", "= 24 bytes"});
}

TEST(ReadPcdErrors, LyingCompressedSizes) {
  const std::vector<Eigen::Vector3f> points(50, Eigen::Vector3f(1, 2, 3));
  const std::vector<std::byte> good = CompressedPcd(points, 50, 1);
  const std::string marker = "DATA binary_compressed\n";
  const std::string text(reinterpret_cast<const char*>(good.data()), good.size());
  const std::size_t sizes = text.find(marker) + marker.size();  // The two uint32 sizes.
  std::vector<std::byte> bad = good;
  bad[sizes + 4] = std::byte{0xff};  // Uncompressed size no longer 50 * 14.
  ExpectParseError([&] { ReadPcd(bad, "mem.pcd"); },
                   {"uncompressed size", "declares 50 points of 14 bytes"});
  bad = good;
  bad[sizes + 2] = std::byte{0x10};  // Compressed size past the end of the file.
  ExpectParseError([&] { ReadPcd(bad, "mem.pcd"); }, {"compressed size", "bytes follow"});
  bad = good;
  bad.resize(sizes + 5);
  ExpectParseError([&] { ReadPcd(bad, "mem.pcd"); }, {"needs 8 bytes of sizes"});
  bad = good;
  bad[sizes + 8] = std::byte{31};  // First chunk: a literal run longer than the block.
  ExpectParseError([&] { ReadPcd(bad, "mem.pcd"); }, {"mem.pcd: byte", "LZF:"});
  // A tiny block that claims a huge expansion is refused before allocating.
  std::vector<std::byte> huge =
      Bytes(Header("x y z", "4 4 4", "F F F", "1 1 1", 10000000, 1, "binary_compressed"));
  AppendValue(&huge, std::uint32_t{4});
  AppendValue(&huge, std::uint32_t{120000000});
  AppendValue(&huge, std::uint32_t{0});
  ExpectParseError([&] { ReadPcd(huge, "mem.pcd"); }, {"at most 88 times"});
}

TEST(ReadPcdErrors, BadNumbersInAsciiData) {
  ExpectFails(XyzHeader(1, "ascii") + "1 abc 3\n", {":11:", "field y value 'abc'"});
  ExpectFails(XyzHeader(1, "ascii") + "1 2 3 4\n", {":11:", "4 values, expected 3"});
  ExpectFails(XyzHeader(1, "ascii") + "1 2\n", {"2 values, expected 3"});
  ExpectFails(XyzHeader(1, "ascii") + "1 2 1e39\n", {"field z value '1e39'"});
  ExpectFails(XyzHeader(1, "ascii") + "1 2 3.0.0\n", {"'3.0.0'"});
  ExpectFails(Header("x y z l", "4 4 4 1", "F F F U", "1 1 1 1", 1, 1, "ascii") + "1 2 3 256\n",
              {"field l value '256' is not a U1 number"});
  ExpectFails(Header("x y z l", "4 4 4 1", "F F F I", "1 1 1 1", 1, 1, "ascii") + "1 2 3 1.5\n",
              {"field l value '1.5'"});
  ExpectFails(Header("x y z", "8 4 4", "F F F", "1 1 1", 1, 1, "ascii") + "1e300 2 3\n",
              {"field x value '1e300'", "fits a float"});
  ExpectFails(Header("x y z rgba", "4 4 4 4", "F F F U", "1 1 1 1", 1, 1, "ascii") + "1 2 3 -1\n",
              {"colour value '-1'"});
}

TEST(ReadPcdErrors, BadBinaryValue) {
  std::vector<std::byte> data = Bytes(Header("x y z", "8 8 8", "F F F", "1 1 1", 1, 1, "binary"));
  AppendValue(&data, 1.0);
  AppendValue(&data, 1e300);
  AppendValue(&data, 1.0);
  ExpectParseError([&] { ReadPcd(data, "mem.pcd"); },
                   {"mem.pcd: byte", "field y of point 0 is beyond the float range"});
}

TEST(ReadPcdErrors, BadTypesSizesAndCounts) {
  ExpectFails(Header("x y z", "4 4 4", "F F X", "1 1 1", 1, 1, "ascii"),
              {":5:", "TYPE 'X' of field 'z' is not F, I or U"});
  ExpectFails(Header("x y z", "4 4 3", "F F F", "1 1 1", 1, 1, "ascii"),
              {":4:", "TYPE F with SIZE 3"});
  ExpectFails(Header("x y z", "4 4 2", "F F F", "1 1 1", 1, 1, "ascii"), {"TYPE F with SIZE 2"});
  ExpectFails(Header("x y z", "4 4 four", "F F F", "1 1 1", 1, 1, "ascii"),
              {"SIZE 'four' of field 'z' is not an integer"});
  ExpectFails(Header("x y z n", "4 4 4 4", "F F F F", "1 1 1 0", 1, 1, "ascii"),
              {":6:", "COUNT '0' of field 'n'"});
  ExpectFails(Header("x y z n", "4 4 4 4", "F F F F", "1 1 1 99999999", 1, 1, "ascii"),
              {"COUNT '99999999'"});
  ExpectFails(Header("x y z", "4 4", "F F F", "1 1 1", 1, 1, "ascii"),
              {":4:", "SIZE has 2 values for 3 FIELDS"});
  ExpectFails(Header("x y z", "4 4 4", "F F F F", "1 1 1", 1, 1, "ascii"),
              {"TYPE has 4 values for 3 FIELDS"});
}

TEST(ReadPcdErrors, BadHeaderLines) {
  const std::string good = XyzHeader(1, "ascii") + "1 2 3\n";
  std::string s = good;
  ExpectFails(s.replace(s.find("VERSION 0.7"), 11, "VERSION 2.0"), {":2:", "unsupported VERSION"});
  s = good;
  ExpectFails(s.replace(s.find("WIDTH"), 5, "WIDHT"), {":7:", "unknown header keyword 'WIDHT'"});
  s = good;
  ExpectFails(s.replace(s.find("HEIGHT"), 0, "WIDTH 1\n"),
              {":8:", "WIDTH repeated (first on line 7)"});
  s = good;
  ExpectFails(s.replace(s.find("HEIGHT 1\n"), 9, ""), {"the header has no HEIGHT line"});
  s = good;
  ExpectFails(s.replace(s.find("WIDTH 1"), 7, "WIDTH -1"), {"WIDTH '-1' is not a non-negative"});
  s = good;
  ExpectFails(s.replace(s.find("WIDTH 1"), 7, "WIDTH 1 2"), {"WIDTH needs one value, got 2"});
  s = good;
  ExpectFails(s.replace(s.find("DATA ascii"), 10, "DATA zip"), {"unknown DATA 'zip'"});
  ExpectFails(XyzHeader(1, "ascii").substr(0, XyzHeader(1, "ascii").find("POINTS")),
              {"the file ends before a DATA line"});
  ExpectFails(Header("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii", "VIEWPOINT 0 0 0 1 0 0\n"),
              {":9:", "VIEWPOINT needs 7 values"});
  ExpectFails(
      Header("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii", "VIEWPOINT 0 0 0 0 0 0 0\n"),
      {"quaternion has norm 0"});
  ExpectFails(
      Header("x y z", "4 4 4", "F F F", "1 1 1", 1, 1, "ascii", "VIEWPOINT 0 0 nan 1 0 0 0\n"),
      {"VIEWPOINT value 'nan' is not a finite number"});
}

TEST(ReadPcdErrors, Limits) {
  std::string fields;
  std::string sizes;
  std::string types;
  for (std::size_t i = 0; i < kMaxCloudFields + 1; ++i) {
    fields += i == 0 ? "x" : i == 1 ? " y" : i == 2 ? " z" : " f" + std::to_string(i);
    sizes += " 4";
    types += " F";
  }
  ExpectFails("FIELDS " + fields + "\nSIZE" + sizes + "\nTYPE" + types +
                  "\nWIDTH 1\nHEIGHT 1\nPOINTS 1\nDATA ascii\n",
              {"1025 fields exceed the limit of 1024"});
  ExpectFails(Header("x y z", "4 4 4", "F F F", "1 1 1", kMaxCloudPoints + 1, 1, "binary"),
              {"POINTS 134217729 exceeds the limit"});
  ExpectFails(Header("x y z", "4 4 4", "F F F", "1 1 1", std::uint64_t{1} << 32, 1, "binary"),
              {"WIDTH 4294967296 exceeds the limit"});
  // No DATA within the header limit.
  ExpectFails(std::string(kMaxHeaderBytes + 10, '#'), {"no DATA line in the first"});
}

TEST(ReadPcdErrors, GarbageAndEmpty) {
  ExpectFails("", {"ends before a DATA line"});
  ExpectFails("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", {"unknown header keyword"});
  std::string garbage;
  for (int i = 0; i < 5000; ++i) garbage += static_cast<char>((i * 7919) % 251);
  ExpectParseError([&] { Parse(garbage); }, {"mem.pcd:"});
}

TEST(ReadPcdErrors, MissingFileNamesIt) {
  ExpectParseError([] { ReadPcd(std::filesystem::path("/nonexistent/dir/cloud.pcd")); },
                   {"/nonexistent/dir/cloud.pcd", "no such file"});
  ExpectParseError([] { ReadPcd(std::filesystem::temp_directory_path()); }, {"not a regular file"});
}

// --- real files --------------------------------------------------------------------------------

TEST(ReadPcdReal, TerrainMed) {
  FOOTHOLD_REAL_DATA_FILE(path, "terrain_med.pcd");
  const PointCloud c = ReadPcd(path);
  EXPECT_EQ(c.size(), 68913u);
  EXPECT_EQ(c.width, 68913u);
  EXPECT_EQ(c.height, 1u);
  EXPECT_FALSE(c.has_viewpoint);  // VERSION .7, no VIEWPOINT line.
  EXPECT_EQ(c.sensor_origin, Eigen::Vector3d::Zero());
  EXPECT_FALSE(c.HasColour());
  EXPECT_EQ(CountValidPoints(c), 68913u);
  // The ground of the tilted frame: many points at z -1.4..-1.2.
  std::size_t ground = 0;
  for (const Eigen::Vector3f& p : c.points) ground += (p.z() > -1.4f && p.z() < -1.2f) ? 1 : 0;
  EXPECT_GT(ground, c.size() / 10);
  const Eigen::AlignedBox3f box = ValidBounds(c);
  EXPECT_TRUE(box.min().allFinite() && box.max().allFinite());
  EXPECT_GT(box.min().z(), -2.0f);  // Within a few meters of the head lidar.
  EXPECT_LT(box.max().norm(), 10.0f);
}

TEST(ReadPcdReal, TiltedSteps) {
  FOOTHOLD_REAL_DATA_FILE(path, "tilted-steps.pcd");
  const PointCloud c = ReadPcd(path);
  EXPECT_EQ(c.size(), 181648u);
  EXPECT_FALSE(c.IsOrganized());
  EXPECT_FALSE(c.has_viewpoint);
  EXPECT_EQ(CountValidPoints(c), 181648u);
  std::size_t floor = 0;
  std::size_t tops = 0;
  for (const Eigen::Vector3f& p : c.points) {
    floor += (p.z() > -0.06f && p.z() < 0.02f) ? 1 : 0;  // The floor at z ~ -0.02.
    tops += (p.z() > 0.12f && p.z() < 0.38f) ? 1 : 0;    // Block tops at 0.14-0.36 m.
  }
  EXPECT_GT(floor, c.size() / 4);
  EXPECT_GT(tops, c.size() / 20);
  EXPECT_GT(ValidBounds(c).min().z(), -0.2f);
}

TEST(ReadPcdReal, KinectStairWithPadding) {
  FOOTHOLD_REAL_DATA_FILE(path, "0000_cloud.pcd");
  const PointCloud c = ReadPcd(path);  // 3912 bytes of padding after the data: ignored.
  EXPECT_EQ(c.size(), 217088u);
  EXPECT_EQ(c.width, 512u);
  EXPECT_EQ(c.height, 424u);
  EXPECT_TRUE(c.has_viewpoint);
  EXPECT_EQ(c.sensor_origin, Eigen::Vector3d::Zero());
  EXPECT_EQ(c.sensor_orientation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  ASSERT_EQ(c.rgba.size(), c.size());
  ASSERT_EQ(c.fields.size(), 4u);
  EXPECT_EQ(c.fields[3].name, "rgba");
  EXPECT_EQ(c.fields[3].type, 'U');
  std::size_t zeros = 0;
  for (const Eigen::Vector3f& p : c.points) zeros += p.isZero(0) ? 1 : 0;
  EXPECT_EQ(zeros, 109u);  // Invalid points stored as (0, 0, 0), not NaN.
  EXPECT_EQ(CountValidPoints(c), 217088u);
  const Eigen::AlignedBox3f box = ValidBounds(c);
  EXPECT_GE(box.min().x(), 0.0f);  // +x points down along gravity, toward the stair.
  EXPECT_LT(box.max().x(), 2.0f);
}

TEST(ReadPcdReal, RegionGrowingBinaryCompressed) {
  FOOTHOLD_REAL_DATA_FILE(path, "region_growing_rgb_tutorial.pcd");
  const PointCloud c = ReadPcd(path);
  EXPECT_EQ(c.size(), 307200u);
  EXPECT_EQ(c.width, 640u);
  EXPECT_EQ(c.height, 480u);
  EXPECT_EQ(CountValidPoints(c), 259847u);
  EXPECT_TRUE(c.has_viewpoint);
  // VIEWPOINT 0 0 0 0 1 0 0: qw = 0, qx = 1.
  EXPECT_EQ(c.sensor_orientation.coeffs(), Eigen::Vector4d(1, 0, 0, 0));
  EXPECT_EQ(c.rgba.size(), c.size());
  EXPECT_EQ(c.fields[3].name, "rgb");
  EXPECT_EQ(c.fields[3].type, 'F');
  const Eigen::AlignedBox3f box = ValidBounds(c);
  EXPECT_GT(box.min().z(), 0.5f);  // Camera frame: z forward.
  EXPECT_LT(box.max().z(), 4.5f);
}

TEST(ReadPcdReal, TableSceneMugBinaryCompressed) {
  FOOTHOLD_REAL_DATA_FILE(path, "table_scene_mug_stereo_textured.pcd");
  const PointCloud c = ReadPcd(path);
  EXPECT_EQ(c.size(), 307200u);
  EXPECT_EQ(c.width, 640u);
  EXPECT_EQ(c.height, 480u);
  EXPECT_EQ(CountValidPoints(c), 209280u);
  EXPECT_EQ(c.fields[3].name, "rgba");
  const Eigen::AlignedBox3f box = ValidBounds(c);
  EXPECT_GT(box.min().z(), 0.5f);
  EXPECT_LT(box.max().z(), 3.0f);
  // Every invalid point is NaN in all three coordinates.
  for (const Eigen::Vector3f& p : c.points) {
    if (!IsValidPoint(p)) {
      ASSERT_TRUE(p.array().isNaN().all());
    }
  }
}

}  // namespace
}  // namespace foothold

#include "foothold/io/cloud_io.h"

#include <filesystem>
#include <stdexcept>

#include <gtest/gtest.h>

#include "foothold/common/error.h"
#include "foothold/io/pcd.h"
#include "foothold/io/ply.h"
#include "io/cloud_round_trip.h"
#include "io/io_test_util.h"
#include "io/test_png.h"
#include "support/test_data.h"

namespace foothold {
namespace {

class CloudIoTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::MakeTempDir("cloud_io"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(CloudIoTest, FormatFromExtension) {
  EXPECT_EQ(CloudFormatFromPath("a/b.pcd"), CloudFormat::kPcd);
  EXPECT_EQ(CloudFormatFromPath("B.PLY"), CloudFormat::kPly);
  EXPECT_EQ(CloudFormatFromPath("depth.Png"), CloudFormat::kDepthPng);
  EXPECT_EQ(ToString(CloudFormat::kPly), "ply");
  test::ExpectParseError([] { CloudFormatFromPath("cloud.xyz"); },
                         {"cloud.xyz", "unknown cloud format '.xyz'"});
  test::ExpectParseError([] { CloudFormatFromPath("noext"); }, {"noext", "unknown cloud format"});
}

TEST_F(CloudIoTest, WritesAndReadsByExtension) {
  const PointCloud in = test::RandomCloud(9, 4, true, 2);
  for (const char* name : {"c.pcd", "c.ply", "C.PCD"}) {
    WriteCloud(in, dir_ / name);
    EXPECT_TRUE(test::SamePointsBitwise(in, ReadCloud(dir_ / name))) << name;
  }
  // The PCD writer and the PLY writer were used: the files start with their magic.
  EXPECT_EQ(test::ReadBytes(dir_ / "c.ply")[0], std::byte{'p'});
  EXPECT_EQ(test::ReadBytes(dir_ / "c.pcd")[0], std::byte{'#'});
  test::ExpectParseError([&] { WriteCloud(in, dir_ / "c.png"); }, {"c.png", "depth image"});
  test::ExpectParseError([&] { WriteCloud(in, dir_ / "c.txt"); }, {"unknown cloud format"});
}

TEST_F(CloudIoTest, DepthImageNeedsIntrinsics) {
  const std::filesystem::path png = dir_ / "d.png";
  test::WriteBytes(png, test::EncodeDepthPng(2, 2, {0, 5000, 10000, 1}));
  EXPECT_THROW(ReadCloud(png), std::invalid_argument);
  CloudReadOptions options;
  options.intrinsics = PinholeIntrinsics{500, 500, 0.5, 0.5};
  options.depth_units_per_meter = 5000;
  const PointCloud c = ReadCloud(png, options);
  EXPECT_EQ(c.width, 2u);
  EXPECT_EQ(c.height, 2u);
  EXPECT_EQ(CountValidPoints(c), 3u);
  EXPECT_EQ(c.points[1].z(), 1.0f);
  EXPECT_EQ(c.points[2].z(), 2.0f);
  options.depth_units_per_meter = 0;
  EXPECT_THROW(ReadCloud(png, options), std::invalid_argument);
  options.depth_units_per_meter = 1000;
  options.intrinsics->fx = -1;
  EXPECT_THROW(ReadCloud(png, options), std::invalid_argument);
}

TEST_F(CloudIoTest, MissingFilesNameTheFile) {
  for (const char* name : {"none.pcd", "none.ply", "none.png"}) {
    CloudReadOptions options;
    options.intrinsics = PinholeIntrinsics{500, 500, 0, 0};
    const std::filesystem::path path = dir_ / name;
    test::ExpectParseError([&] { ReadCloud(path, options); }, {path.string(), "no such file"});
  }
}

// FOOTHOLD_REAL_DATA_FILE's first argument must be spelled `path` (it is also the macro's
// parameter name, which would replace std::filesystem::path).
TEST_F(CloudIoTest, ReadsTheRealPcd) {
  FOOTHOLD_REAL_DATA_FILE(path, "terrain_med.pcd");
  EXPECT_EQ(ReadCloud(path).size(), 68913u);
}

TEST_F(CloudIoTest, ReadsTheRealDepthImage) {
  FOOTHOLD_REAL_DATA_FILE(path, "TUM_depth.png");
  CloudReadOptions options;
  options.depth_units_per_meter = 5000;
  options.intrinsics = PinholeIntrinsics{525, 525, 319.5, 239.5};
  EXPECT_EQ(CountValidPoints(ReadCloud(path, options)), 248250u);
}

}  // namespace
}  // namespace foothold

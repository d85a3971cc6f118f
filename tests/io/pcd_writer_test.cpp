#include <filesystem>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "foothold/io/pcd.h"
#include "io/cloud_round_trip.h"
#include "io/io_test_util.h"
#include "support/test_data.h"

namespace foothold {
namespace {

class WritePcdTest : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = test::MakeTempDir("pcd_writer"); }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::filesystem::path dir_;
};

TEST_F(WritePcdTest, RoundTripIsBitIdentical) {
  for (std::uint32_t seed = 0; seed < 12; ++seed) {
    const bool organized = seed % 3 != 0;
    const PointCloud in =
        test::RandomCloud(organized ? 37 : 500, organized ? 11 : 1, seed % 4 < 2, seed);
    const std::filesystem::path path = dir_ / ("c" + std::to_string(seed) + ".pcd");
    WritePcd(in, path);
    const PointCloud out = ReadPcd(path);
    EXPECT_TRUE(test::SamePointsBitwise(in, out)) << "seed " << seed;
    EXPECT_EQ(out.IsOrganized(), organized);
    EXPECT_TRUE(out.has_viewpoint);  // Always written.
    EXPECT_EQ(out.sensor_origin, in.sensor_origin);
    EXPECT_EQ(out.sensor_orientation.coeffs(), in.sensor_orientation.coeffs());
    ASSERT_EQ(out.fields.size(), in.HasColour() ? 4u : 3u);
    if (in.HasColour()) {
      EXPECT_EQ(out.fields[3].name, "rgba");
    }
  }
}

TEST_F(WritePcdTest, EmptyCloud) {
  PointCloud in;
  const PointCloud out = ReadPcd(EncodePcd(in), "mem.pcd");
  EXPECT_EQ(out.size(), 0u);
  EXPECT_EQ(out.height, 1u);
}

TEST_F(WritePcdTest, HeaderIsPcdV07Binary) {
  const PointCloud in = test::RandomCloud(4, 2, false, 3);
  const std::vector<std::byte> bytes = EncodePcd(in);
  const std::string text(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  EXPECT_NE(text.find("VERSION 0.7\nFIELDS x y z\n"), std::string::npos);
  EXPECT_NE(text.find("WIDTH 4\nHEIGHT 2\nVIEWPOINT "), std::string::npos);
  EXPECT_NE(text.find("POINTS 8\nDATA binary\n"), std::string::npos);
  EXPECT_EQ(bytes.size(), text.find("DATA binary\n") + 12 + 8 * 12);
}

TEST_F(WritePcdTest, InvalidCloudIsRejected) {
  PointCloud c = test::RandomCloud(3, 2, true, 0);
  c.width = 4;
  EXPECT_THROW(EncodePcd(c), std::invalid_argument);
  c = test::RandomCloud(3, 2, true, 0);
  c.rgba.pop_back();
  EXPECT_THROW(EncodePcd(c), std::invalid_argument);
  c = test::RandomCloud(3, 2, false, 0);
  c.sensor_orientation = Eigen::Quaterniond(2, 0, 0, 0);
  EXPECT_THROW(EncodePcd(c), std::invalid_argument);
}

TEST_F(WritePcdTest, UnwritablePathNamesTheFile) {
  const std::filesystem::path path = dir_ / "missing" / "out.pcd";
  try {
    WritePcd(test::RandomCloud(2, 1, false, 0), path);
    FAIL() << "no exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos) << e.what();
  }
}

TEST_F(WritePcdTest, RealFilesRoundTrip) {
  for (const char* file :
       {"0000_cloud.pcd", "region_growing_rgb_tutorial.pcd", "table_scene_mug_stereo_textured.pcd",
        "terrain_med.pcd", "tilted-steps.pcd"}) {
    SCOPED_TRACE(file);
    FOOTHOLD_REAL_DATA_FILE(path, file);
    const PointCloud in = ReadPcd(path);
    const PointCloud out = ReadPcd(EncodePcd(in), file);
    EXPECT_TRUE(test::SamePointsBitwise(in, out));
    EXPECT_EQ(out.sensor_origin, in.sensor_origin);
    EXPECT_EQ(out.sensor_orientation.coeffs(), in.sensor_orientation.coeffs());
  }
}

}  // namespace
}  // namespace foothold

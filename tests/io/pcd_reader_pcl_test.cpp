// foothold's PCD and PLY readers against PCL's (PCL is a test-only peer, never in the library).
#include <bit>
#include <cstdint>
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/io/ply_io.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "foothold/io/pcd.h"
#include "foothold/io/ply.h"
#include "io/cloud_round_trip.h"
#include "support/test_data.h"

namespace foothold {
namespace {

/// Same grid and, point by point, the same bits (NaN where NaN) as PCL's cloud.
::testing::AssertionResult SameAsPcl(const PointCloud& ours,
                                     const pcl::PointCloud<pcl::PointXYZ>& pcl) {
  if (ours.width != pcl.width || ours.height != pcl.height || ours.size() != pcl.size()) {
    return ::testing::AssertionFailure()
           << "grid " << ours.width << "x" << ours.height << " (" << ours.size() << ") vs PCL "
           << pcl.width << "x" << pcl.height << " (" << pcl.size() << ")";
  }
  for (std::size_t i = 0; i < ours.size(); ++i) {
    const float theirs[3] = {pcl[i].x, pcl[i].y, pcl[i].z};
    for (int a = 0; a < 3; ++a) {
      const float mine = ours.points[i](a);
      const bool same =
          (std::isnan(mine) && std::isnan(theirs[a])) ||
          std::bit_cast<std::uint32_t>(mine) == std::bit_cast<std::uint32_t>(theirs[a]);
      if (!same) {
        return ::testing::AssertionFailure()
               << "point " << i << " coordinate " << a << ": " << mine << " vs PCL " << theirs[a];
      }
    }
  }
  return ::testing::AssertionSuccess();
}

class PcdReaderPcl : public ::testing::TestWithParam<const char*> {};

TEST_P(PcdReaderPcl, SamePointsGridAndViewpoint) {
  FOOTHOLD_REAL_DATA_FILE(path, GetParam());
  const PointCloud ours = ReadPcd(path);
  pcl::PointCloud<pcl::PointXYZ> theirs;
  ASSERT_EQ(pcl::io::loadPCDFile(path.string(), theirs), 0);
  EXPECT_TRUE(SameAsPcl(ours, theirs));
  EXPECT_EQ(ours.sensor_origin.cast<float>(), theirs.sensor_origin_.head<3>());
  EXPECT_EQ(ours.sensor_orientation.cast<float>().coeffs(), theirs.sensor_orientation_.coeffs());
  // Colour: PCL's packed rgba, bit for bit.
  if (ours.HasColour()) {
    pcl::PointCloud<pcl::PointXYZRGBA> coloured;
    ASSERT_EQ(pcl::io::loadPCDFile(path.string(), coloured), 0);
    ASSERT_EQ(coloured.size(), ours.rgba.size());
    for (std::size_t i = 0; i < ours.rgba.size(); ++i)
      ASSERT_EQ(ours.rgba[i], coloured[i].rgba) << i;
  }
}

INSTANTIATE_TEST_SUITE_P(RealFiles, PcdReaderPcl,
                         ::testing::Values("0000_cloud.pcd", "region_growing_rgb_tutorial.pcd",
                                           "table_scene_mug_stereo_textured.pcd", "terrain_med.pcd",
                                           "tilted-steps.pcd"));

TEST(PcdWriterPcl, PclReadsWhatWeWrite) {
  const std::filesystem::path dir = test::MakeTempDir("pcd_pcl");
  for (std::uint32_t seed = 0; seed < 4; ++seed) {
    const PointCloud in = test::RandomCloud(seed % 2 ? 31 : 400, seed % 2 ? 9 : 1, false, seed);
    const std::filesystem::path path = dir / "c.pcd";
    WritePcd(in, path);
    pcl::PointCloud<pcl::PointXYZ> theirs;
    ASSERT_EQ(pcl::io::loadPCDFile(path.string(), theirs), 0);
    EXPECT_TRUE(SameAsPcl(in, theirs)) << "seed " << seed;
    EXPECT_EQ(in.sensor_origin.cast<float>(), theirs.sensor_origin_.head<3>());
  }
  std::filesystem::remove_all(dir);
}

TEST(PlyReaderPcl, SameAsPclOnFilesWeWrite) {
  const std::filesystem::path dir = test::MakeTempDir("ply_pcl");
  for (PlyFormat format :
       {PlyFormat::kBinaryLittleEndian, PlyFormat::kAscii, PlyFormat::kBinaryBigEndian}) {
    for (bool colour : {false, true}) {
      SCOPED_TRACE(static_cast<int>(format) * 2 + colour);
      const PointCloud in = test::RandomCloud(25, 20, colour, 4);
      const std::filesystem::path path = dir / "c.ply";
      WritePly(in, path, format);
      const PointCloud ours = ReadPly(path);
      pcl::PointCloud<pcl::PointXYZ> theirs;
      ASSERT_EQ(pcl::io::loadPLYFile(path.string(), theirs), 0);
      EXPECT_TRUE(SameAsPcl(ours, theirs));  // Organization (obj_info), NaN and inf included.
      if (format != PlyFormat::kAscii) {
        EXPECT_TRUE(test::SamePointsBitwise(in, ours));  // Ascii keeps NaN but not its payload.
      }
    }
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace foothold

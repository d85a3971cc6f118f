#include "foothold/cloud/point_cloud.h"

#include <limits>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>

#include "io/cloud_round_trip.h"

namespace foothold {
namespace {

TEST(PointCloud, ValidCountAndBoundsMatchBruteForce) {
  for (std::uint32_t seed = 0; seed < 50; ++seed) {
    const PointCloud c = test::RandomCloud(20 + seed, 3, false, seed);
    std::size_t valid = 0;
    Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::infinity());
    Eigen::Vector3f hi = -lo;
    for (const Eigen::Vector3f& p : c.points) {
      bool ok = true;
      for (int a = 0; a < 3; ++a) ok = ok && std::isfinite(p(a));
      if (!ok) continue;
      ++valid;
      for (int a = 0; a < 3; ++a) {
        lo(a) = std::min(lo(a), p(a));
        hi(a) = std::max(hi(a), p(a));
      }
    }
    EXPECT_EQ(CountValidPoints(c), valid);
    const Eigen::AlignedBox3f box = ValidBounds(c);
    ASSERT_FALSE(box.isEmpty());
    EXPECT_EQ(box.min(), lo);
    EXPECT_EQ(box.max(), hi);
  }
}

TEST(PointCloud, EmptyAndAllInvalid) {
  PointCloud c;
  EXPECT_EQ(CountValidPoints(c), 0u);
  EXPECT_TRUE(ValidBounds(c).isEmpty());
  EXPECT_FALSE(c.IsOrganized());
  EXPECT_NO_THROW(ValidatePointCloud(c));
  const float nan = std::numeric_limits<float>::quiet_NaN();
  c.points = {Eigen::Vector3f(nan, 0, 0),
              Eigen::Vector3f(0, std::numeric_limits<float>::infinity(), 0)};
  c.width = 2;
  EXPECT_EQ(CountValidPoints(c), 0u);
  EXPECT_TRUE(ValidBounds(c).isEmpty());
}

TEST(PointCloud, ValidateNamesTheBrokenRule) {
  PointCloud c = test::RandomCloud(4, 3, true, 1);
  EXPECT_NO_THROW(ValidatePointCloud(c));
  c.height = 2;
  try {
    ValidatePointCloud(c);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "PointCloud.points.size() = 12: must equal width * height = 4 * 2");
  }
  c = test::RandomCloud(4, 3, true, 1);
  c.rgba.resize(5);
  EXPECT_THROW(ValidatePointCloud(c), std::invalid_argument);
  c = test::RandomCloud(4, 3, false, 1);
  c.sensor_origin.y() = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(ValidatePointCloud(c), std::invalid_argument);
  c = test::RandomCloud(4, 3, false, 1);
  c.sensor_orientation.coeffs() *= 1.001;
  EXPECT_THROW(ValidatePointCloud(c), std::invalid_argument);
}

}  // namespace
}  // namespace foothold

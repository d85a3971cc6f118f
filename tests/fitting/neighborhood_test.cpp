#include "foothold/fitting/neighborhood.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "support/depth_camera_sim.h"
#include "support/thrown_message.h"

namespace foothold {
namespace {

// The definition, written out independently: valid points with |p - c|^2 <= r^2 in double.
std::vector<std::size_t> BruteForce(const PointCloud& cloud, const Eigen::Vector3d& c, double r) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    const Eigen::Vector3f& p = cloud.points[i];
    if (!(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()))) continue;
    const double dx = double(p.x()) - c.x();
    const double dy = double(p.y()) - c.y();
    const double dz = double(p.z()) - c.z();
    if (dx * dx + dy * dy + dz * dz <= r * r) out.push_back(i);
  }
  return out;
}

PointCloud RandomCloud(std::size_t n, double nan_fraction, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  PointCloud cloud;
  cloud.points.resize(n);
  cloud.width = static_cast<std::uint32_t>(n);
  cloud.height = 1;
  for (Eigen::Vector3f& p : cloud.points) {
    p = Eigen::Vector3f(float(u(rng)), float(u(rng)), float(0.3 * u(rng)));
    if (unit(rng) < nan_fraction) p.y() = std::numeric_limits<float>::quiet_NaN();
  }
  // Exact duplicates and points exactly on a query sphere.
  for (std::size_t i = 0; i + 1 < n; i += 97) cloud.points[i + 1] = cloud.points[i];
  return cloud;
}

PointCloud SimulatedCloud(std::uint64_t seed) {
  return test::RenderDepth(test::SimCamera{}, test::DefaultScene(), 0.05, 0.002, seed);
}

// Seeds on valid pixels of an organized cloud, plus centres off the cloud.
std::vector<Eigen::Vector3d> QueryCentres(const PointCloud& cloud, int count,
                                          std::mt19937_64& rng) {
  std::vector<Eigen::Vector3d> centres;
  std::uniform_int_distribution<std::size_t> pick(0, cloud.points.size() - 1);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  while (static_cast<int>(centres.size()) < count) {
    const Eigen::Vector3f& p = cloud.points[pick(rng)];
    if (!p.allFinite()) continue;
    Eigen::Vector3d c = p.cast<double>();
    if (centres.size() % 3 == 1) c += Eigen::Vector3d(u(rng), u(rng), u(rng));  // off-surface
    centres.push_back(c);
  }
  return centres;
}

TEST(NeighborhoodIndex, KdTreeMatchesBruteForceOnRandomClouds) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.2, 1.2);
  std::uniform_real_distribution<double> radius(0.0, 0.6);
  int nonempty = 0;
  for (std::size_t n : {0u, 1u, 5u, 200u, 3000u}) {
    const PointCloud cloud = RandomCloud(n, 0.1, rng);
    const NeighborhoodIndex index(cloud);
    EXPECT_EQ(index.method(), NeighborhoodSearch::kKdTree);
    EXPECT_EQ(index.cloud_size(), n);
    for (int q = 0; q < 200; ++q) {
      Eigen::Vector3d c(u(rng), u(rng), 0.3 * u(rng));
      if (n > 0 && q % 4 == 0 && std::isfinite(cloud.points[q % n].y())) {
        c = cloud.points[q % n].cast<double>();  // the seed itself must be in its neighborhood
      }
      const double r = q % 50 == 0 ? 0.0 : (q % 50 == 1 ? 10.0 : radius(rng));
      const std::vector<std::size_t> expected = BruteForce(cloud, c, r);
      ASSERT_EQ(index.Radius(c, r), expected) << "n " << n << " query " << q;
      nonempty += !expected.empty();
    }
  }
  EXPECT_GT(nonempty, 400);
}

TEST(NeighborhoodIndex, PointsExactlyOnTheSphereAreIncluded) {
  PointCloud cloud;
  cloud.points = {Eigen::Vector3f(0.5f, 0.0f, 0.0f), Eigen::Vector3f(0.0f, -0.25f, 0.0f),
                  Eigen::Vector3f(0.0f, 0.0f, 0.5000001f)};
  cloud.width = 3;
  const NeighborhoodIndex index(cloud);
  EXPECT_EQ(index.Radius(Eigen::Vector3d::Zero(), 0.5), (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(index.Radius(Eigen::Vector3d(0.0, -0.25, 0.0), 0.0), (std::vector<std::size_t>{1}));
}

TEST(NeighborhoodIndex, ImageWindowEqualsKdTreeOnSimulatedDepthImages) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> radius(0.01, 0.3);
  for (std::uint64_t seed : {1u, 2u}) {
    const PointCloud cloud = SimulatedCloud(seed);
    const NeighborhoodIndex window(cloud);
    const NeighborhoodIndex tree(cloud, NeighborhoodSearch::kKdTree);
    ASSERT_EQ(window.method(), NeighborhoodSearch::kImageWindow);
    ASSERT_EQ(window.valid_count(), tree.valid_count());
    std::size_t total = 0;
    std::vector<std::size_t> a;
    std::vector<std::size_t> b;
    for (const Eigen::Vector3d& c : QueryCentres(cloud, 150, rng)) {
      const double r = total % 7 == 0 ? 0.11 : radius(rng);
      window.Radius(c, r, &a);
      tree.Radius(c, r, &b);
      ASSERT_EQ(a, b) << "centre " << c.transpose() << " r " << r;
      total += a.size();
    }
    EXPECT_GT(total, 150u * 1000u);  // the neighborhoods are big, not trivially empty
  }
}

TEST(NeighborhoodIndex, ImageWindowMatchesBruteForceNearAndBehindTheCamera) {
  const PointCloud cloud = SimulatedCloud(3);
  const NeighborhoodIndex window(cloud, NeighborhoodSearch::kImageWindow);
  // Balls containing the camera centre, reaching behind it, wider than the view, far away.
  const std::vector<std::pair<Eigen::Vector3d, double>> queries = {
      {Eigen::Vector3d(0.0, 0.0, 0.0), 1.0},  {Eigen::Vector3d(0.0, 0.0, -0.5), 1.3},
      {Eigen::Vector3d(0.0, 0.3, 0.6), 0.7},  {Eigen::Vector3d(0.0, 0.0, 1.0), 5.0},
      {Eigen::Vector3d(0.0, 0.0, -3.0), 0.5}, {Eigen::Vector3d(30.0, 0.0, 1.0), 0.5},
      {Eigen::Vector3d(0.1, 0.6, 0.9), 0.0},  {Eigen::Vector3d(0.0, 0.0, 1.0), 1e200}};
  for (const auto& [c, r] : queries) {
    EXPECT_EQ(window.Radius(c, r), BruteForce(cloud, c, r)) << c.transpose() << " r " << r;
  }
  std::mt19937_64 rng(5);
  for (const Eigen::Vector3d& c : QueryCentres(cloud, 12, rng)) {
    EXPECT_EQ(window.Radius(c, 0.11), BruteForce(cloud, c, 0.11));
  }
}

// A camera-frame cloud moved by (offset, -offset / 2, 0) m with its viewpoint, where float's
// spacing grows with the distance from the origin.
PointCloud MovedFromTheOrigin(const PointCloud& camera, double offset) {
  PointCloud cloud = test::TransformCloud(camera, Eigen::Matrix3d::Identity(),
                                          Eigen::Vector3d(offset, -0.5 * offset, 0.0));
  cloud.has_viewpoint = offset > 0.0;
  cloud.sensor_origin = Eigen::Vector3d(offset, -0.5 * offset, 0.0);
  return cloud;
}

// The window decides most pixels in float and only the undecided band in double
// (PinholeWindow::MakeFloatBand): spheres through a cloud point, a hair larger and smaller, must
// still split the pixels exactly as the double predicate does, near the origin and far from it
// (where float's spacing approaches the radius), and for radii down to float's subnormal range.
TEST(NeighborhoodIndex, ImageWindowDecidesTheSphereEdgeAsTheDoublePredicate) {
  std::mt19937_64 rng(21);
  const PointCloud camera = SimulatedCloud(6);
  for (const double offset : {0.0, 1e3, 2e4}) {
    const PointCloud cloud = MovedFromTheOrigin(camera, offset);
    const NeighborhoodIndex window(cloud);
    ASSERT_EQ(window.method(), NeighborhoodSearch::kImageWindow) << offset;
    std::uniform_int_distribution<std::size_t> pick(0, cloud.points.size() - 1);
    std::size_t found = 0;
    for (int q = 0; q < 60; ++q) {
      const Eigen::Vector3f& a = cloud.points[pick(rng)];
      const Eigen::Vector3f& b = cloud.points[pick(rng)];
      if (!a.allFinite() || !b.allFinite()) continue;
      const Eigen::Vector3d c = a.cast<double>() + Eigen::Vector3d(1e-3, -2e-3, 5e-4) * (q % 3);
      const double through_b = (b.cast<double>() - c).norm();
      for (const double r :
           {through_b, std::nextafter(through_b, 0.0), std::nextafter(through_b, 1.0), 0.11,
            0.11 * (1.0 + 1e-7), 1e-9, 1e-30}) {
        const std::vector<std::size_t> got = window.Radius(c, r);
        ASSERT_EQ(got, BruteForce(cloud, c, r)) << "offset " << offset << " r " << r;
        found += got.size();
      }
    }
    EXPECT_GT(found, 1000u) << offset;
  }
}

TEST(NeighborhoodIndex, ImageWindowFindsTheCameraInAMovedCloud) {
  const PointCloud camera = SimulatedCloud(4);
  const Eigen::Matrix3d R =
      Eigen::AngleAxisd(2.0, Eigen::Vector3d(0.3, -1.0, 0.5).normalized()).toRotationMatrix();
  // (a) Rotated about the camera centre (an IMU-levelled frame): no viewpoint needed.
  // (b) Moved to a world frame, with the sensor pose as the PCD viewpoint.
  // (c) The same with the stored orientation wrong (only the origin is used).
  PointCloud rotated = test::TransformCloud(camera, R, Eigen::Vector3d::Zero());
  PointCloud world = test::TransformCloud(camera, R, Eigen::Vector3d(1.0, -2.0, 0.7));
  world.has_viewpoint = true;
  world.sensor_origin = Eigen::Vector3d(1.0, -2.0, 0.7);
  world.sensor_orientation = Eigen::Quaterniond(R);
  PointCloud wrong = world;
  wrong.sensor_orientation = Eigen::Quaterniond(0.0, 1.0, 0.0, 0.0);
  std::mt19937_64 rng(8);
  for (const PointCloud* cloud : {&rotated, &world, &wrong}) {
    const NeighborhoodIndex window(*cloud);
    const NeighborhoodIndex tree(*cloud, NeighborhoodSearch::kKdTree);
    ASSERT_EQ(window.method(), NeighborhoodSearch::kImageWindow);
    for (const Eigen::Vector3d& c : QueryCentres(*cloud, 40, rng)) {
      ASSERT_EQ(window.Radius(c, 0.11), tree.Radius(c, 0.11));
    }
  }
}

TEST(NeighborhoodIndex, ZeroReturnsAreCheckedOutsideTheWindow) {
  // Some sensors store invalid returns as (0, 0, 0): valid points that no pixel ray explains.
  PointCloud cloud = SimulatedCloud(5);
  for (std::size_t i = 0; i < cloud.points.size(); i += 1009) cloud.points[i].setZero();
  const NeighborhoodIndex window(cloud);
  ASSERT_EQ(window.method(), NeighborhoodSearch::kImageWindow);
  const std::vector<std::size_t> at_origin = window.Radius(Eigen::Vector3d::Zero(), 0.05);
  EXPECT_EQ(at_origin, BruteForce(cloud, Eigen::Vector3d::Zero(), 0.05));
  EXPECT_GT(at_origin.size(), 100u);
  EXPECT_EQ(window.Radius(Eigen::Vector3d(0, 0.2, 0.5), 0.9),
            BruteForce(cloud, Eigen::Vector3d(0, 0.2, 0.5), 0.9));
}

TEST(NeighborhoodIndex, ShuffledOrganizedCloudIsNotAPinholeImage) {
  PointCloud cloud = SimulatedCloud(6);
  std::mt19937_64 rng(2);
  std::shuffle(cloud.points.begin(), cloud.points.end(), rng);
  const NeighborhoodIndex automatic(cloud);
  EXPECT_EQ(automatic.method(), NeighborhoodSearch::kKdTree);
  EXPECT_THROW(NeighborhoodIndex(cloud, NeighborhoodSearch::kImageWindow), std::invalid_argument);
  const Eigen::Vector3d c =
      cloud
          .points[std::find_if(cloud.points.begin(), cloud.points.end(),
                               [](const Eigen::Vector3f& p) { return std::isfinite(p.x()); }) -
                  cloud.points.begin()]
          .cast<double>();
  EXPECT_EQ(automatic.Radius(c, 0.11), BruteForce(cloud, c, 0.11));
}

TEST(NeighborhoodIndex, ImageWindowRejectsUnorganizedAndMisshapenClouds) {
  std::mt19937_64 rng(1);
  PointCloud cloud = RandomCloud(500, 0.0, rng);
  try {
    NeighborhoodIndex index(cloud, NeighborhoodSearch::kImageWindow);
    ADD_FAILURE() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("not organized"), std::string::npos) << e.what();
  }
  cloud.width = 20;
  cloud.height = 30;  // 600 != 500
  EXPECT_THROW(NeighborhoodIndex(cloud, NeighborhoodSearch::kImageWindow), std::invalid_argument);
  EXPECT_EQ(NeighborhoodIndex(cloud).method(), NeighborhoodSearch::kKdTree);
}

TEST(NeighborhoodIndex, BadQueriesThrow) {
  std::mt19937_64 rng(1);
  const NeighborhoodIndex index(RandomCloud(50, 0.0, rng));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_THROW(index.Radius(Eigen::Vector3d(nan, 0, 0), 0.1), std::invalid_argument);
  EXPECT_THROW(index.Radius(Eigen::Vector3d(0, 0, inf), 0.1), std::invalid_argument);
  EXPECT_THROW(index.Radius(Eigen::Vector3d::Zero(), -0.1), std::invalid_argument);
  EXPECT_THROW(index.Radius(Eigen::Vector3d::Zero(), nan), std::invalid_argument);
  EXPECT_THROW(index.Radius(Eigen::Vector3d::Zero(), inf), std::invalid_argument);
  EXPECT_THROW(index.Radius(Eigen::Vector3d::Zero(), 0.1, nullptr), std::invalid_argument);
}

TEST(NeighborhoodIndex, ReusesTheCallersVector) {
  const PointCloud cloud = SimulatedCloud(7);
  const NeighborhoodIndex index(cloud);
  std::vector<std::size_t> out;
  out.reserve(cloud.points.size());
  const std::size_t* data = out.data();
  index.Radius(Eigen::Vector3d(0.0, 0.5, 1.2), 0.3, &out);
  EXPECT_FALSE(out.empty());
  index.Radius(Eigen::Vector3d(0.0, 0.5, 1.2), 0.05, &out);
  EXPECT_EQ(out.data(), data);
  index.Radius(Eigen::Vector3d(50.0, 0.0, 0.0), 0.05, &out);
  EXPECT_TRUE(out.empty());
}

TEST(NeighborhoodIndex, IndependentOfTheSourceCloudsLifetime) {
  std::mt19937_64 rng(3);
  auto cloud = std::make_unique<PointCloud>(RandomCloud(300, 0.0, rng));
  const PointCloud copy = *cloud;
  const NeighborhoodIndex index(*cloud);
  cloud.reset();
  EXPECT_EQ(index.Radius(Eigen::Vector3d::Zero(), 0.5),
            BruteForce(copy, Eigen::Vector3d::Zero(), 0.5));
}

// The box of RadiusOverBox, written out independently: |a_k . (p - c)| <= h_k in double.
bool OverBox(const Eigen::Vector3f& p, const Eigen::Vector3d& c,
             const Eigen::Matrix<double, 2, 3>& axes, const Eigen::Vector2d& half, double slack) {
  const Eigen::Vector3d d = p.cast<double>() - c;
  return std::abs(axes.row(0).dot(d)) <= half.x() + slack &&
         std::abs(axes.row(1).dot(d)) <= half.y() + slack;
}

// Checks one RadiusOverBox query against the brute force: the ball as Radius gives it, and over
// the box every point of the ball that is over it in double, in increasing order, plus only
// points within the documented margin of it. Returns the number of points over the box.
std::size_t ExpectOverBox(const NeighborhoodIndex& index, const PointCloud& cloud,
                          const Eigen::Vector3d& c, double r,
                          const Eigen::Matrix<double, 2, 3>& axes, const Eigen::Vector2d& half) {
  std::vector<std::size_t> ball;
  std::vector<std::size_t> over;
  index.RadiusOverBox(c, r, axes, half, &ball, &over);
  const std::vector<std::size_t> expected = BruteForce(cloud, c, r);
  EXPECT_EQ(ball, expected) << "c " << c.transpose() << " r " << r;
  EXPECT_TRUE(std::is_sorted(over.begin(), over.end()));
  EXPECT_TRUE(std::includes(ball.begin(), ball.end(), over.begin(), over.end()));
  const double margin = 1e-6 * (c.cwiseAbs().sum() + r);
  std::size_t exact = 0;
  for (const std::size_t i : expected) {
    const bool in = OverBox(cloud.points[i], c, axes, half, 0.0);
    const bool listed = std::binary_search(over.begin(), over.end(), i);
    if (in) {
      ++exact;
      EXPECT_TRUE(listed) << "point " << i << " over the box is missing, c " << c.transpose();
    } else if (listed) {
      EXPECT_TRUE(OverBox(cloud.points[i], c, axes, half, margin))
          << "point " << i << " is listed beyond the margin";
    }
  }
  return exact;
}

// A random box orientation: level with a random yaw (a sole on flat ground), or any rotation.
Eigen::Matrix<double, 2, 3> RandomAxes(int q, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-M_PI, M_PI);
  std::normal_distribution<double> normal;
  const Eigen::Vector3d axis =
      q % 2 == 0 ? Eigen::Vector3d::UnitZ()
                 : Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized();
  return Eigen::AngleAxisd(angle(rng), axis).toRotationMatrix().topRows<2>();
}

// RadiusOverBox on random boxes, with both search methods, on a depth image (with some (0, 0, 0)
// returns, which the window checks outside its pixels) and on an unorganized cloud.
TEST(NeighborhoodIndex, RadiusOverBoxFindsTheBallAndEveryPointOverTheBox) {
  std::mt19937_64 rng(31);
  std::uniform_real_distribution<double> side(0.0, 0.2);
  PointCloud depth = SimulatedCloud(8);
  for (std::size_t i = 0; i < depth.points.size(); i += 1009) depth.points[i].setZero();
  const PointCloud random = RandomCloud(3000, 0.1, rng);
  for (const PointCloud* cloud : {static_cast<const PointCloud*>(&depth), &random}) {
    for (const NeighborhoodSearch method :
         {NeighborhoodSearch::kAuto, NeighborhoodSearch::kKdTree}) {
      const NeighborhoodIndex index(*cloud, method);
      std::size_t over = 0;
      int q = 0;
      for (const Eigen::Vector3d& c : QueryCentres(*cloud, 60, rng)) {
        over += ExpectOverBox(index, *cloud, c, q % 5 == 0 ? 0.6 : 0.19, RandomAxes(q, rng),
                              Eigen::Vector2d(side(rng), side(rng)));
        ++q;
      }
      EXPECT_GT(over, 500u);
    }
  }
  // Around the zero returns at the camera centre.
  const NeighborhoodIndex window(depth);
  EXPECT_GT(ExpectOverBox(window, depth, Eigen::Vector3d::Zero(), 0.05, RandomAxes(1, rng),
                          Eigen::Vector2d(0.1, 0.05)),
            100u);
}

// Boxes whose sides pass exactly through points of the ball (in double), near the origin and far
// from it, where float's spacing grows: the window's float box test must keep every one of them
// (a test in float without the proven margin loses some).
TEST(NeighborhoodIndex, RadiusOverBoxKeepsPointsOnTheBoxSides) {
  std::mt19937_64 rng(41);
  const PointCloud camera = SimulatedCloud(9);
  for (const double offset : {0.0, 1e3, 2e4}) {
    const PointCloud cloud = MovedFromTheOrigin(camera, offset);
    const NeighborhoodIndex window(cloud);
    ASSERT_EQ(window.method(), NeighborhoodSearch::kImageWindow) << offset;
    std::size_t on_sides = 0;
    int q = 0;
    for (const Eigen::Vector3d& c : QueryCentres(cloud, 40, rng)) {
      const Eigen::Matrix<double, 2, 3> axes = RandomAxes(q++, rng);
      // Each side through a ball point: the box's half sides are those points' coordinates.
      const std::vector<std::size_t> ball = BruteForce(cloud, c, 0.19);
      if (ball.size() < 2) continue;
      std::uniform_int_distribution<std::size_t> pick(0, ball.size() - 1);
      for (int k = 0; k < 20; ++k) {
        const Eigen::Vector3d a = cloud.points[ball[pick(rng)]].cast<double>() - c;
        const Eigen::Vector3d b = cloud.points[ball[pick(rng)]].cast<double>() - c;
        const Eigen::Vector2d half(std::abs(axes.row(0).dot(a)), std::abs(axes.row(1).dot(b)));
        ExpectOverBox(window, cloud, c, 0.19, axes, half);
        on_sides += 2;
      }
    }
    EXPECT_GT(on_sides, 1000u) << offset;
  }
}

TEST(NeighborhoodIndex, RadiusOverBoxRejectsBadArguments) {
  std::mt19937_64 rng(2);
  const NeighborhoodIndex index(RandomCloud(50, 0.0, rng));
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const Eigen::Matrix<double, 2, 3> axes = Eigen::Matrix<double, 2, 3>::Identity();
  const Eigen::Vector2d half(0.1, 0.05);
  std::vector<std::size_t> ball;
  std::vector<std::size_t> over;
  const Eigen::Vector3d c = Eigen::Vector3d::Zero();
  EXPECT_NO_THROW(index.RadiusOverBox(c, 0.1, axes, half, &ball, &over));
  EXPECT_THROW(index.RadiusOverBox(c, 0.1, axes, half, nullptr, &over), std::invalid_argument);
  EXPECT_THROW(index.RadiusOverBox(c, 0.1, axes, half, &ball, nullptr), std::invalid_argument);
  EXPECT_THROW(index.RadiusOverBox(c, 0.1, axes, half, &ball, &ball), std::invalid_argument);
  EXPECT_THROW(index.RadiusOverBox(Eigen::Vector3d(nan, 0, 0), 0.1, axes, half, &ball, &over),
               std::invalid_argument);
  EXPECT_THROW(index.RadiusOverBox(c, -0.1, axes, half, &ball, &over), std::invalid_argument);
  Eigen::Matrix<double, 2, 3> long_axis = axes;
  long_axis(1, 2) = 0.01;  // row norm above 1 + 1e-6
  EXPECT_THROW(index.RadiusOverBox(c, 0.1, long_axis, half, &ball, &over), std::invalid_argument);
  Eigen::Matrix<double, 2, 3> nan_axis = axes;
  nan_axis(0, 1) = nan;
  EXPECT_THROW(index.RadiusOverBox(c, 0.1, nan_axis, half, &ball, &over), std::invalid_argument);
  EXPECT_THROW(index.RadiusOverBox(c, 0.1, axes, Eigen::Vector2d(-0.1, 0.1), &ball, &over),
               std::invalid_argument);
  EXPECT_THROW(index.RadiusOverBox(c, 0.1, axes, Eigen::Vector2d(0.1, nan), &ball, &over),
               std::invalid_argument);
  try {
    index.RadiusOverBox(c, 0.1, long_axis, half, &ball, &over);
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("axes_W.row(1)"), std::string::npos) << e.what();
  }
}

// Every floor(i n / m)-th of `all` (m = min(n, max_points)), as RadiusSample documents.
std::vector<std::size_t> EveryKth(const std::vector<std::size_t>& all, std::size_t max_points) {
  const std::size_t n = all.size();
  const std::size_t m = std::min(n, max_points);
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < m; ++i) out.push_back(all[i * n / m]);
  return out;
}

// The ball's points at the pixels whose row and column are multiples of s (brute force).
std::vector<std::size_t> LatticeOf(const PointCloud& cloud, const std::vector<std::size_t>& ball,
                                   std::size_t s) {
  std::vector<std::size_t> out;
  for (const std::size_t i : ball) {
    if ((i % cloud.width) % s == 0 && (i / cloud.width) % s == 0) out.push_back(i);
  }
  return out;
}

TEST(NeighborhoodIndex, RadiusSampleIsEveryKthPointOfTheBallOnAKdTree) {
  std::mt19937_64 rng(21);
  const PointCloud cloud = SimulatedCloud(3);
  const NeighborhoodIndex tree(cloud, NeighborhoodSearch::kKdTree);
  std::vector<std::size_t> sample;
  for (const Eigen::Vector3d& c : QueryCentres(cloud, 60, rng)) {
    for (const std::size_t max_points : {1u, 7u, 256u, 100000u}) {
      const std::vector<std::size_t> ball = BruteForce(cloud, c, 0.12);
      EXPECT_EQ(tree.RadiusSample(c, 0.12, max_points, &sample), ball.size());
      ASSERT_EQ(sample, EveryKth(ball, max_points)) << c.transpose() << " m " << max_points;
    }
  }
}

TEST(NeighborhoodIndex, RadiusSampleIsEveryKthLatticePointOfTheBallOnAnImage) {
  // Points off the camera model, which the window keeps off its pixels: (0, 0, 0) returns spread
  // over the image, and a cluster (every other pixel of a 40 x 40 block moved 1 cm sideways).
  PointCloud zeros = SimulatedCloud(4);
  for (std::size_t i = 0; i < zeros.points.size(); i += 1009) zeros.points[i].setZero();
  PointCloud moved = SimulatedCloud(4);
  std::vector<Eigen::Vector3d> block_centres;
  for (std::uint32_t row = 100; row < 140; ++row) {
    for (std::uint32_t col = 150; col < 190; ++col) {
      Eigen::Vector3f& p = moved.points[row * moved.width + col];
      if (!p.allFinite()) continue;
      if ((row + col) % 2 == 0) p.x() += 0.01f;
      if (row % 8 == 0 && col % 8 == 0) block_centres.push_back(p.cast<double>());
    }
  }
  ASSERT_GT(block_centres.size(), 5u);
  std::mt19937_64 rng(22);
  std::uniform_real_distribution<double> radius(0.02, 0.3);
  std::vector<std::size_t> sample;
  int strided = 0;
  int every_pixel = 0;
  for (const PointCloud* cloud : {&zeros, &moved}) {
    const NeighborhoodIndex window(*cloud);
    ASSERT_EQ(window.method(), NeighborhoodSearch::kImageWindow);
    std::vector<Eigen::Vector3d> centres = QueryCentres(*cloud, 120, rng);
    centres.push_back(Eigen::Vector3d::Zero());  // the zero returns
    if (cloud == &moved) centres.insert(centres.end(), block_centres.begin(), block_centres.end());
    for (std::size_t q = 0; q < centres.size(); ++q) {
      const Eigen::Vector3d& c = centres[q];
      const double r = q % 5 == 0 ? 0.123 : radius(rng);
      const std::size_t max_points = q % 2 == 0 ? 256 : 64;
      const std::size_t n = window.RadiusSample(c, r, max_points, &sample);
      const std::vector<std::size_t> ball = BruteForce(*cloud, c, r);
      ASSERT_EQ(sample.size(), std::min(ball.size(), max_points)) << c.transpose() << " r " << r;
      // Some stride s explains the sample and the count: every k-th of the ball's points at the
      // lattice's pixels (points off the model by their pixel too), and n = their number s^2.
      bool explained = false;
      for (std::size_t s = 1; s <= 64 && !explained; ++s) {
        const std::vector<std::size_t> lattice = LatticeOf(*cloud, ball, s);
        if (s > 1 && lattice.size() < max_points) continue;  // RadiusSample reads every pixel
        if (n == lattice.size() * s * s && sample == EveryKth(lattice, max_points)) {
          explained = true;
          (s > 1 ? strided : every_pixel) += 1;
        }
      }
      EXPECT_TRUE(explained) << c.transpose() << " r " << r << " n " << n;
    }
  }
  // Both kinds were seen: dense balls read on a lattice, small or thin ones on every pixel.
  EXPECT_GT(strided, 40);
  EXPECT_GT(every_pixel, 20);
}

TEST(NeighborhoodIndex, RadiusSampleRejectsBadArguments) {
  std::mt19937_64 rng(3);
  const NeighborhoodIndex index(RandomCloud(50, 0.0, rng));
  std::vector<std::size_t> sample;
  const Eigen::Vector3d c = Eigen::Vector3d::Zero();
  EXPECT_NO_THROW(index.RadiusSample(c, 0.1, 1, &sample));
  EXPECT_NE(test::ThrownMessage<std::invalid_argument>([&] {
              index.RadiusSample(c, 0.1, 0, &sample);
            }).find("max_points"),
            std::string::npos);
  EXPECT_THROW(index.RadiusSample(c, 0.1, 8, nullptr), std::invalid_argument);
  EXPECT_THROW(index.RadiusSample(Eigen::Vector3d(0, NAN, 0), 0.1, 8, &sample),
               std::invalid_argument);
  EXPECT_THROW(index.RadiusSample(c, -0.1, 8, &sample), std::invalid_argument);
}

}  // namespace
}  // namespace foothold

// The positive residual on synthetic clouds with known heights above the sole.
#include "foothold/contact/positive_residual.h"

#include <cmath>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/contact/rectangular_foot.h"
#include "foothold/contact/spherical_foot.h"
#include "foothold/fitting/neighborhood.h"
#include "support/depth_camera_sim.h"

namespace foothold {
namespace {

struct Expected {
  std::vector<Eigen::Vector3f> cloud_W;
  std::size_t in = 0;
  std::size_t above = 0;
  double sum_sq = 0.0;
  double highest = -INFINITY;
};

// Points in the sole frame at known heights over the footprint, some outside it, some
// invalid; then moved to the world by X_WS.
Expected MakeCloud(const Foot& foot, const Pose& X_WS, double extent, std::mt19937& rng) {
  std::uniform_real_distribution<double> xy(-extent, extent);
  std::uniform_real_distribution<double> height(-0.02, 0.01);
  Expected e;
  for (int i = 0; i < 3000; ++i) {
    const Eigen::Vector2d p(xy(rng), xy(rng));
    const double h = height(rng);
    const Eigen::Vector3d p_S(p.x(), p.y(), (foot.InFootprint(p) ? foot.SoleHeight(p) : 0.0) + h);
    e.cloud_W.push_back(X_WS.ToWorld(p_S).cast<float>());
  }
  // The float cloud is what the residual sees: the expected heights come from it.
  for (const Eigen::Vector3f& p_W : e.cloud_W) {
    const Eigen::Vector3d back = X_WS.ToLocal(p_W.cast<double>());
    if (!foot.InFootprint(back.head<2>())) continue;
    const double hb = back.z() - foot.SoleHeight(back.head<2>());
    ++e.in;
    e.highest = std::max(e.highest, hb);
    if (hb > 0.0) {
      ++e.above;
      e.sum_sq += hb * hb;
    }
  }
  e.cloud_W.push_back(Eigen::Vector3f(NAN, 0.0f, 0.0f));
  e.cloud_W.push_back(Eigen::Vector3f(0.0f, INFINITY, 0.0f));
  return e;
}

TEST(PositiveResidual, KnownHeightsOverFlatAndRoundSoles) {
  std::mt19937 rng(11);
  const Pose X_WS(Eigen::Vector3d(0.3, -0.5, 1.1), Eigen::Vector3d(1.0, 2.0, 0.5));
  const RectangularFoot rect(0.2, 0.1);
  const SphericalFoot ball(0.04);
  for (const Foot* foot : {static_cast<const Foot*>(&rect), static_cast<const Foot*>(&ball)}) {
    const Expected e = MakeCloud(*foot, X_WS, 0.15, rng);
    const PositiveResidual r = ComputePositiveResidual(*foot, X_WS, e.cloud_W);
    EXPECT_GT(e.in, 100u);
    EXPECT_GT(e.above, 20u);
    EXPECT_EQ(r.points_in_footprint, e.in);
    EXPECT_EQ(r.points_above, e.above);
    EXPECT_NEAR(r.rms_m, std::sqrt(e.sum_sq / e.above), 1e-12);
    EXPECT_NEAR(r.max_height_m, e.highest, 1e-12);
    EXPECT_EQ(r.threshold_m, kDefaultPositiveResidualThreshold_m);
    EXPECT_EQ(r.risky, r.rms_m > 3.17e-3);
  }
}

TEST(PositiveResidual, ExactValuesAndThreshold) {
  // Four points above a flat sole at 1, 2, 3 and 4 mm, one below, one outside.
  const RectangularFoot foot(0.2, 0.1);
  const Pose X_WS;
  const std::vector<Eigen::Vector3f> cloud = {{0.0f, 0.0f, 0.001f},     {0.05f, 0.02f, 0.002f},
                                              {-0.05f, -0.02f, 0.003f}, {0.09f, 0.04f, 0.004f},
                                              {0.0f, 0.0f, -0.01f},     {0.2f, 0.0f, 0.05f}};
  const double rms = std::sqrt((1 + 4 + 9 + 16) / 4.0) * 1e-3;
  PositiveResidual r = ComputePositiveResidual(foot, X_WS, cloud);
  EXPECT_EQ(r.points_in_footprint, 5u);
  EXPECT_EQ(r.points_above, 4u);
  EXPECT_NEAR(r.rms_m, rms, 1e-9);
  EXPECT_NEAR(r.max_height_m, 0.004, 1e-9);
  EXPECT_FALSE(r.risky);  // 2.74 mm < 3.17 mm
  r = ComputePositiveResidual(foot, X_WS, cloud, 2e-3);
  EXPECT_TRUE(r.risky);
  EXPECT_EQ(r.threshold_m, 2e-3);
}

TEST(PositiveResidual, EmptyAndBelowOnly) {
  const RectangularFoot foot(0.2, 0.1);
  PositiveResidual r = ComputePositiveResidual(foot, Pose(), {});
  EXPECT_EQ(r.points_in_footprint, 0u);
  EXPECT_EQ(r.rms_m, 0.0);
  EXPECT_TRUE(std::isnan(r.max_height_m));
  EXPECT_FALSE(r.risky);
  const std::vector<Eigen::Vector3f> below = {{0.0f, 0.0f, -0.001f}};
  r = ComputePositiveResidual(foot, Pose(), below);
  EXPECT_EQ(r.points_in_footprint, 1u);
  EXPECT_EQ(r.points_above, 0u);
  EXPECT_EQ(r.rms_m, 0.0);
  EXPECT_NEAR(r.max_height_m, -0.001, 1e-9);
}

TEST(PositiveResidual, IndexedPointsEqualTheCopiedPoints) {
  std::mt19937 rng(31);
  const RectangularFoot foot(0.2, 0.1);
  const Pose X_WS(Eigen::Vector3d(0.1, -0.3, 0.2), Eigen::Vector3d(0.5, -0.2, 1.0));
  const Expected e = MakeCloud(foot, X_WS, 0.15, rng);
  // Any order, repeats, and the invalid points at the end.
  std::uniform_int_distribution<std::size_t> pick(0, e.cloud_W.size() - 1);
  std::vector<std::size_t> indices;
  std::vector<Eigen::Vector3f> copied;
  for (int i = 0; i < 2000; ++i) {
    indices.push_back(pick(rng));
    copied.push_back(e.cloud_W[indices.back()]);
  }
  indices.push_back(e.cloud_W.size() - 1);
  copied.push_back(e.cloud_W.back());
  const PositiveResidual a = ComputePositiveResidual(foot, X_WS, e.cloud_W, indices, 0.002);
  const PositiveResidual b = ComputePositiveResidual(foot, X_WS, copied, 0.002);
  EXPECT_GT(a.points_above, 100u);
  EXPECT_EQ(a.points_in_footprint, b.points_in_footprint);
  EXPECT_EQ(a.points_above, b.points_above);
  EXPECT_EQ(a.rms_m, b.rms_m);
  EXPECT_EQ(a.max_height_m, b.max_height_m);
  EXPECT_EQ(a.risky, b.risky);
  // An index past the cloud is an error naming it.
  indices[7] = e.cloud_W.size();
  try {
    ComputePositiveResidual(foot, X_WS, e.cloud_W, indices);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& error) {
    EXPECT_NE(std::string(error.what()).find("indices[7]"), std::string::npos) << error.what();
  }
}

// A Foot that forwards to another through the virtual interface only: the residual of a
// RectangularFoot (computed with its type known) must equal the one through Foot.
class Forwarding final : public Foot {
 public:
  explicit Forwarding(const Foot& foot) : foot_(foot) {}
  std::string_view Kind() const override { return foot_.Kind(); }
  std::string Description() const override { return foot_.Description(); }
  std::unique_ptr<Foot> Clone() const override { return foot_.Clone(); }
  bool Contained(const Boundary& b, double yaw, const Eigen::Vector2d& o) const override {
    return foot_.Contained(b, yaw, o);
  }
  std::vector<YawInterval> YawIntervals(const Boundary& b,
                                        const Eigen::Vector2d& o) const override {
    return foot_.YawIntervals(b, o);
  }
  ContactSet Localize(const Patch& p, double yaw, const Eigen::Vector2d& o,
                      double tolerance) const override {
    return foot_.Localize(p, yaw, o, tolerance);
  }
  bool InFootprint(const Eigen::Vector2d& p) const override { return foot_.InFootprint(p); }
  double SoleHeight(const Eigen::Vector2d& p) const override { return foot_.SoleHeight(p); }
  double FootprintRadius() const override { return foot_.FootprintRadius(); }
  std::vector<Eigen::Vector2d> FootprintOutline(int samples) const override {
    return foot_.FootprintOutline(samples);
  }
  bool IsStable(const SupportPolygon& s) const override { return foot_.IsStable(s); }

 private:
  const Foot& foot_;
};

TEST(PositiveResidual, TheRectangularSoleEqualsItsVirtualInterface) {
  std::mt19937 rng(32);
  const RectangularFoot foot(0.2, 0.1);
  const Forwarding generic(foot);
  const Pose X_WS(Eigen::Vector3d(-0.4, 0.2, 0.1), Eigen::Vector3d(0.0, 0.3, 0.5));
  Expected e = MakeCloud(foot, X_WS, 0.12, rng);
  // Points exactly on the footprint's edges and corners.
  for (const double x : {-0.1, 0.1}) {
    for (const double y : {-0.05, 0.0, 0.05}) {
      e.cloud_W.push_back(X_WS.ToWorld(Eigen::Vector3d(x, y, 0.003)).cast<float>());
    }
  }
  const PositiveResidual a = ComputePositiveResidual(foot, X_WS, e.cloud_W, 0.002);
  const PositiveResidual b = ComputePositiveResidual(generic, X_WS, e.cloud_W, 0.002);
  EXPECT_GT(a.points_above, 100u);
  EXPECT_EQ(a.points_in_footprint, b.points_in_footprint);
  EXPECT_EQ(a.points_above, b.points_above);
  EXPECT_EQ(a.rms_m, b.rms_m);
  EXPECT_EQ(a.max_height_m, b.max_height_m);
}

TEST(PositiveResidual, FootprintHalfBoxHoldsTheFootprint) {
  const RectangularFoot rect(0.2, 0.1);
  const SphericalFoot ball(0.04);
  EXPECT_EQ(FootprintHalfBox(rect), Eigen::Vector2d(0.1, 0.05));
  EXPECT_EQ(FootprintHalfBox(ball), Eigen::Vector2d(0.04, 0.04));
  EXPECT_EQ(FootprintHalfBox(Forwarding(rect)), Eigen::Vector2d::Constant(rect.FootprintRadius()));
  std::mt19937 rng(33);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (const Foot* foot : {static_cast<const Foot*>(&rect), static_cast<const Foot*>(&ball)}) {
    const Eigen::Vector2d half = FootprintHalfBox(*foot);
    for (int i = 0; i < 20000; ++i) {
      const Eigen::Vector2d p(u(rng), u(rng));
      if (foot->InFootprint(p)) {
        ASSERT_LE(std::abs(p.x()), half.x());
        ASSERT_LE(std::abs(p.y()), half.y());
      }
    }
  }
}

// The pipeline reads the residual over RadiusOverBox's points over the footprint's box instead of
// the whole ball: the result must be the same, bit for bit, for both feet and search methods.
TEST(PositiveResidual, OverTheBoxOfARadiusSearchEqualsOverTheBall) {
  const PointCloud cloud =
      test::RenderDepth(test::SimCamera{}, test::DefaultScene(), 0.05, 0.002, 4);
  const RectangularFoot rect(0.2, 0.1);
  const SphericalFoot ball(0.05);
  std::mt19937 rng(34);
  std::uniform_int_distribution<std::size_t> pick(0, cloud.points.size() - 1);
  std::uniform_real_distribution<double> tilt(-0.3, 0.3);
  std::uniform_real_distribution<double> yaw(-M_PI, M_PI);
  std::uniform_real_distribution<double> lift(-0.01, 0.01);
  for (const NeighborhoodSearch method : {NeighborhoodSearch::kAuto, NeighborhoodSearch::kKdTree}) {
    const NeighborhoodIndex index(cloud, method);
    std::size_t in_footprint = 0;
    std::vector<std::size_t> near;
    std::vector<std::size_t> over;
    for (int q = 0; q < 80; ++q) {
      const Eigen::Vector3f& p = cloud.points[pick(rng)];
      if (!p.allFinite()) continue;
      const Foot& foot = q % 3 == 2 ? static_cast<const Foot&>(ball) : rect;
      // A sole about the scene's up (the camera's -y rotated by the pitch), tilted and turned.
      const Eigen::Matrix3d R_WS =
          (Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitX()) *
           Eigen::AngleAxisd(tilt(rng), Eigen::Vector3d::UnitY()) *
           Eigen::AngleAxisd(yaw(rng), Eigen::Vector3d(0.0, -0.82, -0.57).normalized()))
              .toRotationMatrix();
      const Pose X_WS = Pose::FromRotation(R_WS, p.cast<double>() + lift(rng) * R_WS.col(2));
      index.RadiusOverBox(X_WS.t(), 0.19, R_WS.leftCols<2>().transpose(), FootprintHalfBox(foot),
                          &near, &over);
      const PositiveResidual a = ComputePositiveResidual(foot, X_WS, cloud.points, near, 0.002);
      const PositiveResidual b = ComputePositiveResidual(foot, X_WS, cloud.points, over, 0.002);
      ASSERT_EQ(a.points_in_footprint, b.points_in_footprint) << q;
      ASSERT_EQ(a.points_above, b.points_above) << q;
      ASSERT_EQ(a.rms_m, b.rms_m) << q;
      ASSERT_EQ(a.max_height_m, b.max_height_m) << q;
      ASSERT_LT(over.size(), near.size()) << q;
      in_footprint += a.points_in_footprint;
    }
    EXPECT_GT(in_footprint, 10000u);
  }
}

TEST(PositiveResidual, BadThresholdThrows) {
  const RectangularFoot foot(0.2, 0.1);
  EXPECT_THROW(ComputePositiveResidual(foot, Pose(), {}, -1e-3), std::invalid_argument);
  EXPECT_THROW(ComputePositiveResidual(foot, Pose(), {}, NAN), std::invalid_argument);
  const std::vector<Eigen::Vector3f> none;
  const std::vector<std::size_t> no_indices;
  EXPECT_THROW(ComputePositiveResidual(foot, Pose(), none, no_indices, -1e-3),
               std::invalid_argument);
}

}  // namespace
}  // namespace foothold

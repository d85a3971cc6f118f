// Feet: the text form, validation, footprints and the yaw rules.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "foothold/contact/rectangular_foot.h"
#include "foothold/contact/spherical_foot.h"

namespace foothold {
namespace {

TEST(Foot, ParsesTheTextForms) {
  std::unique_ptr<Foot> f = ParseFoot("rect:0.20x0.10");
  ASSERT_EQ(f->Kind(), "rect");
  const auto* rect = dynamic_cast<const RectangularFoot*>(f.get());
  ASSERT_NE(rect, nullptr);
  EXPECT_EQ(rect->length_m(), 0.20);
  EXPECT_EQ(rect->width_m(), 0.10);
  EXPECT_EQ(ParseFoot(f->Description())->Description(), f->Description());

  f = ParseFoot("sphere:0.05");
  ASSERT_EQ(f->Kind(), "sphere");
  const auto* ball = dynamic_cast<const SphericalFoot*>(f.get());
  ASSERT_NE(ball, nullptr);
  EXPECT_EQ(ball->radius_m(), 0.05);
  EXPECT_EQ(ParseFoot("sphere:5e-2")->Description(), f->Description());
  EXPECT_EQ(FootForms(), (std::vector<std::string>{"rect:LxW", "sphere:R"}));
}

TEST(Foot, BadTextThrowsNamingTextAndRule) {
  for (const char* text : {"",
                           "rect",
                           "rect:",
                           "rect:0.2",
                           "rect:0.2x",
                           "rect:x0.1",
                           "rect:-0.2x0.1",
                           "rect:0x0.1",
                           "rect:0.2x0",
                           "rect:nanx0.1",
                           "rect:infx0.1",
                           "rect:0.2x0.1x0.3",
                           "rect:0.2 x0.1",
                           "rect: 0.2x0.1",
                           "rect:+0.2x0.1",
                           "rect:1e999x0.1",
                           "RECT:0.2x0.1",
                           "sphere:",
                           "sphere:-1",
                           "sphere:0",
                           "sphere:nan",
                           "sphere:abc",
                           "sphere:0.05m",
                           "ball:0.1",
                           "sphere0.05",
                           ":0.1"}) {
    try {
      ParseFoot(text);
      ADD_FAILURE() << "no exception for \"" << text << "\"";
    } catch (const std::invalid_argument& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("\"" + std::string(text) + "\""), std::string::npos) << what;
      EXPECT_NE(what.find("must be"), std::string::npos) << what;
    }
  }
  std::string message;
  try {
    ParseFoot("ball:0.1");
  } catch (const std::invalid_argument& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("rect:LxW or sphere:R"), std::string::npos) << message;
}

TEST(Foot, ConstructorsRejectBadSizes) {
  for (double bad : {0.0, -0.1, double(NAN), double(INFINITY)}) {
    EXPECT_THROW(RectangularFoot(bad, 0.1), std::invalid_argument);
    EXPECT_THROW(RectangularFoot(0.2, bad), std::invalid_argument);
    EXPECT_THROW(SphericalFoot{bad}, std::invalid_argument);
  }
  // Found by fuzz/contact_fuzzer.cpp: the smallest double's half is 0, and the yaw intervals
  // threw "hy = 0" for a sole accepted as valid. Such a sole is rejected now.
  const double tiny = std::numeric_limits<double>::denorm_min();
  EXPECT_THROW(RectangularFoot(0.2, tiny), std::invalid_argument);
  EXPECT_THROW(RectangularFoot(tiny, 0.1), std::invalid_argument);
  EXPECT_NO_THROW(RectangularFoot(0.2, 2 * tiny));
}

TEST(Foot, FootprintsAndSoles) {
  const RectangularFoot rect(0.2, 0.1);
  EXPECT_TRUE(rect.InFootprint({0.1, 0.05}));
  EXPECT_FALSE(rect.InFootprint({0.1 + 1e-12, 0.0}));
  EXPECT_FALSE(rect.InFootprint({0.0, -0.05 - 1e-12}));
  EXPECT_EQ(rect.SoleHeight({0.05, 0.01}), 0.0);
  EXPECT_EQ(rect.FootprintOutline(), rect.Corners_S());
  EXPECT_EQ(rect.Corners_S().front(), Eigen::Vector2d(0.1, 0.05));

  const SphericalFoot ball(0.05);
  EXPECT_TRUE(ball.InFootprint({0.03, 0.04}));
  EXPECT_FALSE(ball.InFootprint({0.03, 0.0401}));
  EXPECT_EQ(ball.SoleHeight({0.0, 0.0}), 0.0);
  EXPECT_NEAR(ball.SoleHeight({0.03, 0.0}), 0.05 - std::sqrt(0.05 * 0.05 - 0.03 * 0.03), 1e-17);
  EXPECT_NEAR(ball.SoleHeight({0.05, 0.0}), 0.05, 1e-17);
  const std::vector<Eigen::Vector2d> outline = ball.FootprintOutline(16);
  ASSERT_EQ(outline.size(), 16u);
  for (const Eigen::Vector2d& p : outline) EXPECT_NEAR(p.norm(), 0.05, 1e-17);
  EXPECT_THROW(ball.FootprintOutline(2), std::invalid_argument);

  EXPECT_EQ(rect.Clone()->Description(), rect.Description());
  EXPECT_EQ(ball.Clone()->Description(), ball.Description());
}

// The footprint radius is the farthest footprint point from the centre, by brute force over a
// grid of footprint points (InFootprint) and over the outline.
TEST(Foot, FootprintRadiusIsTheFarthestFootprintPoint) {
  const RectangularFoot rect(0.2, 0.1);
  const SphericalFoot ball(0.05);
  for (const Foot* foot : {static_cast<const Foot*>(&rect), static_cast<const Foot*>(&ball)}) {
    double farthest = 0.0;
    const int n = 400;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j <= n; ++j) {
        const Eigen::Vector2d p(-0.1 + 0.2 * i / n, -0.1 + 0.2 * j / n);
        if (foot->InFootprint(p)) farthest = std::max(farthest, p.norm());
      }
    }
    for (const Eigen::Vector2d& p : foot->FootprintOutline(256)) {
      farthest = std::max(farthest, p.norm());
    }
    EXPECT_NEAR(foot->FootprintRadius(), farthest, 1e-15) << foot->Description();
  }
  EXPECT_NEAR(rect.FootprintRadius(), std::sqrt(0.1 * 0.1 + 0.05 * 0.05), 1e-16);
  EXPECT_EQ(ball.FootprintRadius(), 0.05);
}

TEST(Foot, StabilityRules) {
  const RectangularFoot rect(0.2, 0.1);
  const SphericalFoot ball(0.05);
  SupportPolygon point;
  point.vertices_S = {{0, 0}};
  SupportPolygon area = point;
  area.non_collinear = true;
  SupportPolygon none;
  EXPECT_FALSE(rect.IsStable(point));  // a flat sole needs 3 non-collinear contacts
  EXPECT_TRUE(rect.IsStable(area));
  EXPECT_TRUE(ball.IsStable(point));  // a ball stands on one
  EXPECT_FALSE(ball.IsStable(none));
}

TEST(Foot, ContainmentAndYaws) {
  const RectangularFoot rect(0.2, 0.1);
  const SphericalFoot ball(0.05);
  // Inside a circle larger than the sole's enclosing circle, every yaw fits.
  const Boundary big = Boundary::Circle(0.12);
  const std::vector<YawInterval> all = rect.YawIntervals(big, {0, 0});
  ASSERT_EQ(all.size(), 1u);
  EXPECT_NEAR(all[0].lo, 0.0, 1e-9);
  EXPECT_NEAR(all[0].hi, 2 * M_PI, 1e-9);
  EXPECT_TRUE(rect.Contained(big, 1.0, {0, 0}));
  EXPECT_FALSE(rect.Contained(Boundary::Circle(0.1), 0.0, {0, 0}));
  EXPECT_TRUE(rect.YawIntervals(Boundary::Circle(0.1), {0, 0}).empty());
  // The ball turns freely wherever its disk fits.
  EXPECT_EQ(ball.YawIntervals(Boundary::Rectangle(0.1, 0.06), {0.0, 0.005}),
            (std::vector<YawInterval>{{0.0, 2 * M_PI}}));
  EXPECT_TRUE(ball.YawIntervals(Boundary::Rectangle(0.1, 0.06), {0.0, 0.02}).empty());
  EXPECT_TRUE(ball.Contained(Boundary::Rectangle(0.1, 0.06), 3.0, {0.0, 0.005}));
  EXPECT_FALSE(ball.Contained(Boundary::Rectangle(0.1, 0.06), 3.0, {0.0, 0.02}));
}

}  // namespace
}  // namespace foothold

// The whole analysis: containment, yaw choice, pose in the world, stability, residual, JSON.
#include "foothold/contact/contact_analysis.h"

#include <cmath>
#include <limits>
#include <random>
#include <string>

#include <gtest/gtest.h>

#include "foothold/contact/contact_json.h"
#include "foothold/contact/rectangular_foot.h"
#include "foothold/contact/spherical_foot.h"
#include "foothold/geometry/so3.h"

namespace foothold {
namespace {

Eigen::Matrix3d Rz(double a) {
  Eigen::Matrix3d R;
  R << std::cos(a), -std::sin(a), 0, std::sin(a), std::cos(a), 0, 0, 0, 1;
  return R;
}

const Pose kTilted(Eigen::Vector3d(0.4, -0.2, 0.9), Eigen::Vector3d(1.5, -0.5, 0.3));

TEST(ContactAnalysis, PlaneGivesAStableSurfaceContactPosedInTheWorld) {
  const Patch plane(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.15), kTilted);
  const RectangularFoot foot(0.2, 0.1);
  ContactQuery q;
  q.offset_L = {0.01, -0.005};
  q.yaw_rad = 0.7;
  const ContactAnalysis a = AnalyzeContact(plane, foot, q);
  ASSERT_TRUE(a.contained);
  ASSERT_TRUE(a.contact.has_value()) << a.reason;
  EXPECT_EQ(a.rejection, ContactRejection::kNone);
  EXPECT_TRUE(a.reason.empty());
  const Contact& c = *a.contact;
  EXPECT_EQ(c.yaw_rad, 0.7);
  EXPECT_EQ(c.set.type, ContactType::kSurface);
  EXPECT_TRUE(c.stable);
  EXPECT_NEAR(c.support.area_m2, 0.02, 1e-15);
  EXPECT_NEAR(c.support.margin_m, 0.05, 1e-15);
  EXPECT_TRUE(c.support.centre_inside);
  // R_WS = R_WL Rz(yaw), t_WS = t_WL + R_WL (ox, oy, delta).
  EXPECT_LT((c.X_WS.R() - kTilted.R() * Rz(0.7)).norm(), 1e-14);
  EXPECT_LT((c.X_WS.t() - kTilted.ToWorld(Eigen::Vector3d(0.01, -0.005, 0.0))).norm(), 1e-15);
  const std::vector<Eigen::Vector3d> points_L = c.set.AllPoints();
  ASSERT_EQ(points_L.size(), c.points_W.size());
  for (std::size_t i = 0; i < points_L.size(); ++i) {
    EXPECT_LT((c.points_W[i] - kTilted.ToWorld(points_L[i])).norm(), 1e-15);
    // The world points are on the sole: z = 0 in S.
    EXPECT_NEAR(c.X_WS.ToLocal(c.points_W[i]).z(), 0.0, 1e-15);
  }
  EXPECT_FALSE(c.residual.has_value());
}

TEST(ContactAnalysis, PoseLiftsTheSoleByDelta) {
  // A bowl: the sole rests on its highest corners; in S those corners have z = 0.
  const Patch bowl(SurfaceType::kEllipticParaboloid, {3, 6}, Boundary::Ellipse(0.2, 0.15), kTilted);
  const RectangularFoot foot(0.2, 0.1);
  ContactQuery q;
  q.yaw_rad = 0.3;
  const ContactAnalysis a = AnalyzeContact(bowl, foot, q);
  ASSERT_TRUE(a.contact.has_value()) << a.reason;
  const Contact& c = *a.contact;
  EXPECT_GT(c.set.delta_m, 0.0);
  EXPECT_LT((c.X_WS.t() - kTilted.ToWorld(Eigen::Vector3d(0, 0, c.set.delta_m))).norm(), 1e-15);
  ASSERT_EQ(c.points_W.size(), 2u);  // two opposite corners
  for (const Eigen::Vector3d& p : c.points_W) {
    const Eigen::Vector3d p_S = c.X_WS.ToLocal(p);
    EXPECT_NEAR(p_S.z(), 0.0, 1e-15);
    EXPECT_NEAR(std::abs(p_S.x()), 0.1, 1e-15);
    EXPECT_NEAR(std::abs(p_S.y()), 0.05, 1e-15);
  }
  // Two opposite corners are collinear with the centre: not stable, centre on the segment.
  EXPECT_FALSE(c.stable);
  EXPECT_NEAR(c.support.margin_m, 0.0, 1e-15);
  EXPECT_TRUE(c.support.centre_inside);
}

TEST(ContactAnalysis, YawOutsideTheIntervalsAndFeetThatDoNotFit) {
  // A long ellipse: the sole fits only roughly along x.
  const Patch p(SurfaceType::kPlane, {0, 0}, Boundary::Ellipse(0.15, 0.07), Pose());
  const RectangularFoot foot(0.2, 0.1);
  ContactQuery q;
  q.yaw_rad = M_PI / 2;
  ContactAnalysis a = AnalyzeContact(p, foot, q);
  EXPECT_TRUE(a.contained);
  EXPECT_FALSE(a.contact.has_value());
  EXPECT_EQ(a.rejection, ContactRejection::kYawOutside);
  EXPECT_NE(a.reason.find("is outside the valid yaw intervals"), std::string::npos) << a.reason;
  EXPECT_NE(a.reason.find("yaw 1.57"), std::string::npos) << a.reason;
  // Without a requested yaw, a heading along y gives the nearest valid yaw.
  q.yaw_rad.reset();
  q.heading_W = Eigen::Vector3d(0, 1, 0);
  a = AnalyzeContact(p, foot, q);
  ASSERT_TRUE(a.contact.has_value());
  EXPECT_EQ(a.rejection, ContactRejection::kNone);
  EXPECT_TRUE(a.reason.empty());
  EXPECT_EQ(a.contact->yaw_rad, NearestValidYaw(a.yaw_intervals, M_PI / 2));
  EXPECT_NE(a.contact->yaw_rad, M_PI / 2);
  // Too big: contained is false at every yaw.
  const RectangularFoot big(0.4, 0.1);
  a = AnalyzeContact(p, big, ContactQuery{});
  EXPECT_FALSE(a.contained);
  EXPECT_TRUE(a.yaw_intervals.empty());
  EXPECT_FALSE(a.contact.has_value());
  EXPECT_EQ(a.rejection, ContactRejection::kNotContained);
  EXPECT_NE(a.reason.find("does not fit inside the ellipse boundary"), std::string::npos)
      << a.reason;
  const SphericalFoot ball(0.08);
  a = AnalyzeContact(p, ball, ContactQuery{});
  EXPECT_FALSE(a.contained);
  EXPECT_EQ(a.rejection, ContactRejection::kNotContained);
  EXPECT_NE(a.reason.find("sphere:0.08"), std::string::npos) << a.reason;
}

TEST(ContactAnalysis, HeadingIsProjectedIntoThePatchPlane) {
  const Patch p(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.2), kTilted);
  // A world heading made from the patch's local direction at 2.0 rad plus a normal component.
  const Eigen::Vector3d h_W = kTilted.R() * Eigen::Vector3d(std::cos(2.0), std::sin(2.0), 0.7);
  EXPECT_NEAR(HeadingYaw(p, h_W), 2.0, 1e-14);
  EXPECT_NEAR(HeadingYaw(p, -h_W + 1.4 * kTilted.R().col(2)), 2.0 + M_PI, 1e-14);
  // Along the normal: the patch's x axis.
  EXPECT_EQ(HeadingYaw(p, kTilted.R().col(2)), 0.0);
  ContactQuery q;
  q.heading_W = h_W;
  const ContactAnalysis a = AnalyzeContact(p, RectangularFoot(0.2, 0.1), q);
  ASSERT_TRUE(a.contact.has_value());
  EXPECT_NEAR(a.contact->yaw_rad, 2.0, 1e-14);
  // The foot's x axis is the heading's projection.
  const Eigen::Vector3d n = kTilted.R().col(2);
  const Eigen::Vector3d projected = (h_W - h_W.dot(n) * n).normalized();
  EXPECT_LT((a.contact->X_WS.R().col(0) - projected).norm(), 1e-14);
  // Default: the patch x axis (yaw 0 is valid on a circle).
  const ContactAnalysis d = AnalyzeContact(p, RectangularFoot(0.2, 0.1), ContactQuery{});
  ASSERT_TRUE(d.contact.has_value());
  EXPECT_EQ(d.contact->yaw_rad, 0.0);
}

TEST(ContactAnalysis, NearestValidYawOnTheCircle) {
  const std::vector<YawInterval> in = {{0.0, 0.5}, {2.0, 2.5}, {6.0, 2 * M_PI}};
  EXPECT_EQ(NearestValidYaw(in, 0.3), 0.3);
  EXPECT_EQ(NearestValidYaw(in, 1.0), 0.5);
  EXPECT_EQ(NearestValidYaw(in, 1.9), 2.0);
  EXPECT_EQ(NearestValidYaw(in, 5.0), 6.0);
  EXPECT_NEAR(NearestValidYaw(in, -0.1), 2 * M_PI - 0.1, 1e-15);  // wrapped, inside [6, 2 pi]
  EXPECT_NEAR(NearestValidYaw({{1.0, 2.0}}, 6.2), 1.0, 1e-15);    // across 2 pi
  EXPECT_THROW(NearestValidYaw({}, 0.0), std::invalid_argument);
  // A requested yaw is wrapped into [0, 2 pi).
  const Patch p(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.2), Pose());
  ContactQuery q;
  q.yaw_rad = -0.25;
  const ContactAnalysis a = AnalyzeContact(p, RectangularFoot(0.2, 0.1), q);
  ASSERT_TRUE(a.contact.has_value());
  EXPECT_NEAR(a.contact->yaw_rad, 2 * M_PI - 0.25, 1e-15);
}

TEST(ContactAnalysis, BallAndCloud) {
  const Patch dome(SurfaceType::kSphere, {-8, -8}, Boundary::Circle(0.1), kTilted);
  const SphericalFoot ball(0.03);
  // Cloud: points on the ball's lower surface raised by 2 mm, and one far away.
  std::vector<Eigen::Vector3f> cloud;
  ContactQuery q;
  q.offset_L = {0.02, 0.01};
  const ContactAnalysis first = AnalyzeContact(dome, ball, q);
  ASSERT_TRUE(first.contact.has_value());
  const Pose& X_WS = first.contact->X_WS;
  for (int i = 0; i < 10; ++i) {
    const Eigen::Vector2d p(0.002 * i, -0.001 * i);
    cloud.push_back(
        X_WS.ToWorld(Eigen::Vector3d(p.x(), p.y(), ball.SoleHeight(p) + 0.002)).cast<float>());
  }
  cloud.push_back(Eigen::Vector3f(100, 100, 100));
  q.cloud_W = cloud;
  const ContactAnalysis a = AnalyzeContact(dome, ball, q);
  ASSERT_TRUE(a.contact.has_value());
  const Contact& c = *a.contact;
  EXPECT_EQ(c.set.type, ContactType::kPoints);
  EXPECT_TRUE(c.stable);  // one point holds a ball
  EXPECT_EQ(a.yaw_intervals, (std::vector<YawInterval>{{0.0, 2 * M_PI}}));
  ASSERT_TRUE(c.residual.has_value());
  EXPECT_EQ(c.residual->points_in_footprint, 10u);
  EXPECT_EQ(c.residual->points_above, 10u);
  EXPECT_NEAR(c.residual->rms_m, 0.002, 1e-7);
  EXPECT_FALSE(c.residual->risky);
  // The contact is off the apex, on the line from the dome's centre to the ball's.
  EXPECT_GT(c.set.points_L[0].head<2>().norm(), 0.01);
}

TEST(ContactAnalysis, BadQueriesThrow) {
  const Patch p(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.2), Pose());
  const RectangularFoot foot(0.2, 0.1);
  auto expect_throw = [&](const ContactQuery& q, const std::string& field) {
    try {
      AnalyzeContact(p, foot, q);
      ADD_FAILURE() << "no exception for " << field;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  ContactQuery q;
  q.yaw_rad = NAN;
  expect_throw(q, "yaw");
  q = {};
  q.offset_L = {0, INFINITY};
  expect_throw(q, "offset");
  q = {};
  q.heading_W = Eigen::Vector3d::Zero();
  expect_throw(q, "heading");
  q.heading_W = Eigen::Vector3d(NAN, 0, 0);
  expect_throw(q, "heading");
  // Found by fuzz/contact_fuzzer.cpp: a bad heading passed unnoticed when a yaw was given (or no
  // yaw fits), because it was only checked when used. Every field is checked now.
  q.yaw_rad = 0.5;
  expect_throw(q, "heading");
  q.heading_W = Eigen::Vector3d::Zero();
  expect_throw(q, "heading");
  q = {};
  q.contact_tolerance_m = 0.0;
  expect_throw(q, "contact tolerance");
  q = {};
  q.residual_threshold_m = -1.0;
  expect_throw(q, "positive residual threshold");
}

// Found by fuzz/contact_fuzzer.cpp: a subnormal heading is a nonzero direction, but its norm
// underflowed to 0 and it was rejected; a huge one overflowed. Both now give the yaw of their
// direction.
TEST(ContactAnalysis, TinyAndHugeHeadingsGiveTheYawOfTheirDirection) {
  const Patch p(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.2), Pose());
  for (const double scale : {1e-320, 1e-300, 1.0, 1e300}) {
    EXPECT_NEAR(HeadingYaw(p, Eigen::Vector3d(0, scale, 0)), M_PI / 2, 1e-15) << scale;
    EXPECT_NEAR(HeadingYaw(p, Eigen::Vector3d(-scale, -scale, scale)), 1.25 * M_PI, 1e-15) << scale;
  }
  EXPECT_EQ(HeadingYaw(p, Eigen::Vector3d(0, 0, 1e-320)), 0.0);  // along the normal
}

// Found by fuzz/contact_fuzzer.cpp: values far outside the physical range made the lift NaN and
// AnalyzeContact threw from the pose ("Pose.t[0] = -nan"). It now reports no contact, saying why.
TEST(ContactAnalysis, ContactsBeyondDoublePrecisionAreAStatus) {
  ContactQuery q;
  // A 0.45 mm radius of curvature 26 m from the apex of a 22 km paraboloid.
  const Patch steep(SurfaceType::kEllipticParaboloid, {2218.9, 0.999999999999999},
                    Boundary::Ellipse(22102, 16129),
                    Pose(Eigen::Vector3d(0, 0, 261.75), Eigen::Vector3d::Zero()));
  q.offset_L = {26.114, 0};
  const ContactAnalysis a = AnalyzeContact(steep, SphericalFoot(0.024), q);
  EXPECT_FALSE(a.contact.has_value());
  EXPECT_EQ(a.rejection, ContactRejection::kNotRepresentable);
  EXPECT_NE(a.reason.find("not representable"), std::string::npos) << a.reason;
  // A sphere of subnormal curvature (radius 1.4e309 m overflows) under a 64 km ball.
  const Patch flat_sphere(SurfaceType::kSphere, {6.9525599177860659e-310, 6.9525599177860659e-310},
                          Boundary::Circle(63990), Pose());
  const ContactAnalysis b = AnalyzeContact(flat_sphere, SphericalFoot(63990), ContactQuery{});
  EXPECT_FALSE(b.contact.has_value());
  EXPECT_EQ(b.rejection, ContactRejection::kNotRepresentable);
  EXPECT_NE(b.reason.find("not representable"), std::string::npos) << b.reason;
}

// Found by fuzz/contact_fuzzer.cpp: a sole 1799 m long and 5.4e94 m wide on a half-cylinder
// 1.5e195 m long. Its corners' polar angles round to pi/2, so the yaw intervals let it fit at
// one yaw, and Localize then threw: a corner 3.5e82 m from the axis, where no cylinder is.
TEST(ContactAnalysis, AFootprintRoundedOutOfTheCylinderIsAStatus) {
  const Patch cylinder(SurfaceType::kCylinder, {0.0, 1.0},
                       Boundary::Rectangle(1.4917570145498251e195, 0.25708000000000003),
                       Pose(Eigen::Vector3d(1.0000000000000001e-09, 1799, 1.0000000000000001e-09),
                            Eigen::Vector3d::Constant(1.0000000000000001e-09)));
  ContactQuery q;
  q.heading_W = Eigen::Vector3d(1, 6.4749977150395305e+170, -32384);
  q.contact_tolerance_m = 0.061;
  const ContactAnalysis a =
      AnalyzeContact(cylinder, RectangularFoot(1799, 5.443372310605431e+94), q);
  EXPECT_FALSE(a.contact.has_value());
  EXPECT_EQ(a.rejection, ContactRejection::kNotRepresentable);
  EXPECT_NE(a.reason.find("must lie where the cylinder exists"), std::string::npos) << a.reason;
}

TEST(ContactAnalysis, RejectionsHaveNames) {
  EXPECT_EQ(ToString(ContactRejection::kNone), "none");
  EXPECT_EQ(ToString(ContactRejection::kNotContained), "not_contained");
  EXPECT_EQ(ToString(ContactRejection::kYawOutside), "yaw_outside");
  EXPECT_EQ(ToString(ContactRejection::kNotRepresentable), "not_representable");
}

// Found by fuzz/contact_fuzzer.cpp: a 16 km wide sole yawed across a full half-cylinder of
// radius 1 m fits only within 4e-5 rad of 90 degrees; at the end of that interval a corner rounds
// to 5.6e-12 m beyond the rim (a yaw rounded to 1e-16 rad times its 8 km lever), more than the
// domain check's slack of 1e-12 of the radius allowed, and the contact threw. The slack is now
// relative to the footprint's coordinates too.
TEST(ContactAnalysis, LongSolesAtTheEndOfAYawIntervalStayOnAHalfCylinder) {
  const Patch half_cylinder(SurfaceType::kCylinder, {0, 1}, Boundary::Rectangle(22189, 1), kTilted);
  const RectangularFoot sole(1.35, 16129);
  ContactQuery q;
  q.contact_tolerance_m = std::numeric_limits<double>::min();
  const ContactAnalysis a = AnalyzeContact(half_cylinder, sole, q);
  ASSERT_TRUE(a.contact.has_value()) << a.reason;
  EXPECT_NEAR(a.contact->yaw_rad, M_PI / 2, 5e-5);
  for (const Eigen::Vector3d& p : a.contact->points_W) EXPECT_TRUE(p.allFinite());
}

TEST(ContactJson, CarriesEveryField) {
  const Patch bowl(SurfaceType::kCircularParaboloid, {4, 4}, Boundary::Circle(0.2), kTilted);
  const RectangularFoot foot(0.2, 0.1);
  ContactQuery q;
  q.yaw_rad = 0.0;
  const std::vector<Eigen::Vector3f> cloud = {Eigen::Vector3f(50, 50, 50)};
  q.cloud_W = cloud;
  const ContactAnalysis a = AnalyzeContact(bowl, foot, q);
  const nlohmann::json j = ContactToJson(a);
  EXPECT_EQ(j["contained"], true);
  ASSERT_TRUE(j["yaw_intervals"].is_array());
  EXPECT_EQ(j["yaw_intervals"][0].size(), 2u);
  EXPECT_TRUE(j["reason"].is_null());
  const nlohmann::json& c = j["contact"];
  EXPECT_EQ(c["yaw"], 0.0);
  EXPECT_EQ(c["offset"], nlohmann::json::array({0.0, 0.0}));
  EXPECT_DOUBLE_EQ(c["delta"].get<double>(), a.contact->set.delta_m);
  EXPECT_EQ(c["type"], "points");
  EXPECT_EQ(c["points"].size(), 4u);  // the four corners tie on a circular bowl
  EXPECT_EQ(c["points_world"].size(), 4u);
  EXPECT_EQ(c["points"][0].size(), 3u);
  EXPECT_TRUE(c["lines"].empty());
  EXPECT_EQ(c["pose"]["r"].size(), 3u);
  EXPECT_EQ(c["pose"]["t"].size(), 3u);
  EXPECT_EQ(c["stable"], true);
  EXPECT_NEAR(c["support_area"].get<double>(), 0.02, 1e-15);
  EXPECT_NEAR(c["margin"].get<double>(), 0.05, 1e-15);
  EXPECT_EQ(c["support_polygon"].size(), 4u);
  EXPECT_EQ(c["positive_residual"], 0.0);
  EXPECT_EQ(c["points_above"], 0);
  EXPECT_EQ(c["points_in_footprint"], 0);
  EXPECT_TRUE(c["max_height"].is_null());
  EXPECT_EQ(c["residual_threshold"], kDefaultPositiveResidualThreshold_m);
  const Eigen::Vector3d r(c["pose"]["r"][0], c["pose"]["r"][1], c["pose"]["r"][2]);
  EXPECT_LT((Exp(r) - a.contact->X_WS.R()).norm(), 1e-15);

  ContactQuery outside;
  outside.yaw_rad = 0.0;
  const nlohmann::json none = ContactToJson(AnalyzeContact(
      Patch(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.05), Pose()), foot, outside));
  EXPECT_EQ(none["contained"], false);
  EXPECT_TRUE(none["contact"].is_null());
  EXPECT_TRUE(none["reason"].is_string());
  EXPECT_TRUE(none["yaw_intervals"].empty());
}

}  // namespace
}  // namespace foothold

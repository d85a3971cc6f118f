// A bag's transforms through tf2: poses at stamps between /tf messages against an independent
// interpolation (translation linear, rotation slerp) composed with /tf_static; the refusals and
// the lookups that cannot be answered.
#include "foothold/ros/bag_transforms.h"

#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "foothold/common/error.h"
#include "ros/support/ros1_bags.h"
#include "ros/support/transforms.h"
#include "support/test_data.h"

namespace foothold {
namespace {

using internal::ros1::Transform;

// X_parent,child at t_s.
Transform Make(const std::string& parent, const std::string& child, double t_s,
               const Eigen::Vector3d& p, const Eigen::Quaterniond& q, bool is_static) {
  return test::TransformOf(parent, child, test::StampAt(t_s), p, q, is_static);
}

Eigen::Quaterniond Rotation(double angle, const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, axis.normalized()));
}

struct Keyframe {
  double t_s;
  Eigen::Vector3d p;
  Eigen::Quaterniond q;
};

class BagTransformsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = test::MakeTempDir("bag_transforms") / "tf.bag";
    keys_ = {{10.0, {0, 0, 0}, Rotation(0.0, {0, 0, 1})},
             {11.0, {1.0, 0.2, 0.05}, Rotation(0.4, {0.1, 0.2, 1})},
             {12.0, {1.5, 1.2, 0.1}, Rotation(1.3, {-0.2, 0.1, 1})}};
    q_BS_ = Rotation(-2.0, {1, -1, 0.3});
    p_BS_ = {0.2, 0.0, 0.6};
    test::Ros1BagWriter writer(path_.string(), "lz4");
    writer.WriteTransforms({10, 0}, {Make("base", "camera", 0, p_BS_, q_BS_, true)});
    for (const Keyframe& k : keys_) {
      writer.WriteTransforms({static_cast<std::uint32_t>(k.t_s), 0},
                             {Make("/odom", "base", k.t_s, k.p, k.q, false)});
    }
    // A frame that drifts: a transform stamped months after the others, then one at the
    // others' time (tf2 keeps both only when its cache spans both stamps).
    writer.WriteTransforms({12, 1},
                           {Make("odom", "drift", 5e6, {1, 0, 0}, Rotation(0, {0, 0, 1}), false)});
    writer.WriteTransforms({12, 2},
                           {Make("odom", "drift", 10.0, {2, 0, 0}, Rotation(0, {0, 0, 1}), false)});
    // What tf2 would refuse (and print): never stored, counted. A repeat of base at 11 s
    // (another pose: the first is kept), an unnamed child, a frame its own parent, a NaN, a
    // quaternion of norm 0.9.
    writer.WriteTransforms({12, 3},
                           {Make("odom", "base", 11.0, {9, 9, 9}, Rotation(0, {0, 0, 1}), false)});
    const double nan = std::nan("");
    writer.WriteTransforms(
        {12, 5}, {Make("odom", "", 12.5, {0, 0, 0}, Rotation(0, {0, 0, 1}), false),
                  Make("odom", "odom", 12.5, {0, 0, 0}, Rotation(0, {0, 0, 1}), false),
                  Make("odom", "x", 12.5, {nan, 0, 0}, Rotation(0, {0, 0, 1}), false),
                  Make("odom", "y", 12.5, {0, 0, 0}, Eigen::Quaterniond(0.9, 0, 0, 0), false)});
  }

  // X_odom,camera at t by hand: the keyframes' linear and slerp interpolation, then the static.
  Pose Expected(double t_s) const {
    std::size_t i = 0;
    while (keys_[i + 1].t_s < t_s) ++i;
    const Keyframe& a = keys_[i];
    const Keyframe& b = keys_[i + 1];
    const double s = (t_s - a.t_s) / (b.t_s - a.t_s);
    const Eigen::Quaterniond q_OB = a.q.slerp(s, b.q);
    const Eigen::Vector3d p_OB = (1 - s) * a.p + s * b.p;
    return Pose::FromRotation(q_OB.toRotationMatrix(), p_OB) *
           Pose::FromRotation(q_BS_.toRotationMatrix(), p_BS_);
  }

  std::filesystem::path path_;
  std::vector<Keyframe> keys_;
  Eigen::Quaterniond q_BS_;
  Eigen::Vector3d p_BS_;
};

TEST_F(BagTransformsTest, PosesBetweenMessagesAreInterpolatedAndComposed) {
  testing::internal::CaptureStdout();
  testing::internal::CaptureStderr();
  const BagTransforms tf = BagTransforms::Read(path_);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");  // tf2 refused nothing it was given
  EXPECT_EQ(tf.size(), 6u);
  EXPECT_EQ(tf.skipped(), 5u);
  EXPECT_EQ(tf.frames(), (std::vector<std::string>{"base", "camera", "drift", "odom"}));
  for (const auto& [t_s, x] : {std::pair{10.0, 2.0}, std::pair{5e6, 1.0}}) {
    const PoseLookup drift = tf.Lookup("odom", "drift", {static_cast<std::uint32_t>(t_s), 0});
    ASSERT_TRUE(drift.X_TS.has_value()) << drift.error;
    EXPECT_EQ(drift.X_TS->t().x(), x);
  }
  for (const double t_s : {10.0, 10.3, 11.0, 11.25, 11.999, 12.0}) {
    const internal::ros1::Stamp s = test::StampAt(t_s);
    const BagStamp stamp{s.sec, s.nsec};
    for (const std::string target : {"odom", "/odom"}) {
      const PoseLookup lookup = tf.Lookup(target, "camera", stamp);
      ASSERT_TRUE(lookup.X_TS.has_value()) << t_s << ": " << lookup.error;
      const Pose expected = Expected(t_s);
      EXPECT_LT((lookup.X_TS->t() - expected.t()).norm(), 1e-9) << t_s;
      EXPECT_LT((lookup.X_TS->R() - expected.R()).norm(), 1e-9) << t_s;
    }
  }
  // The inverse direction is the inverse pose.
  const PoseLookup back = tf.Lookup("camera", "odom", {11, 500000000});
  ASSERT_TRUE(back.X_TS.has_value());
  EXPECT_LT((back.X_TS->t() - Expected(11.5).Inverse().t()).norm(), 1e-9);
}

TEST_F(BagTransformsTest, UnanswerableLookupsSayWhy) {
  const BagTransforms tf = BagTransforms::Read(path_);
  const PoseLookup future = tf.Lookup("odom", "camera", {13, 0});
  EXPECT_FALSE(future.X_TS.has_value());
  EXPECT_NE(future.error.find("into the future"), std::string::npos) << future.error;
  const PoseLookup past = tf.Lookup("odom", "camera", {9, 0});
  EXPECT_NE(past.error.find("into the past"), std::string::npos) << past.error;
  const PoseLookup unknown = tf.Lookup("map", "camera", {11, 0});
  EXPECT_FALSE(unknown.X_TS.has_value());
  EXPECT_NE(unknown.error.find("map"), std::string::npos) << unknown.error;
  // The static transform alone holds at any time.
  const PoseLookup fixed = tf.Lookup("base", "camera", {99999, 0});
  ASSERT_TRUE(fixed.X_TS.has_value()) << fixed.error;
  EXPECT_LT((fixed.X_TS->t() - p_BS_).norm(), 1e-12);
}

TEST(BagTransforms, ABagWithoutTransformsIsEmpty) {
  FOOTHOLD_REAL_DATA_FILE(bag, "bags/PointCloud2.bag");
  const BagTransforms tf = BagTransforms::Read(bag);
  EXPECT_TRUE(tf.empty());
  EXPECT_TRUE(tf.frames().empty());
  EXPECT_FALSE(tf.Lookup("map", "near_field", {1495810421, 0}).X_TS.has_value());
  EXPECT_THROW(BagTransforms::Read(test::MakeTempDir("bag_tf_missing") / "none.bag"), ParseError);
}

}  // namespace
}  // namespace foothold

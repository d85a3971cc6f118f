#include "foothold/geometry/pose.h"

#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "foothold/geometry/so3.h"
#include "support/random_patch.h"

namespace foothold {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A random pose with |r| up to pi and |t| up to a few meters.
using test::RandomPose;

Eigen::Vector3d RandomPoint(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng));
}

std::string MessageOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "<no std::invalid_argument thrown>";
}

TEST(Pose, IdentityByDefault) {
  const Pose X;
  EXPECT_EQ(X.r(), Eigen::Vector3d::Zero());
  EXPECT_EQ(X.t(), Eigen::Vector3d::Zero());
  EXPECT_EQ(X.R(), Eigen::Matrix3d::Identity());
  const Eigen::Vector3d p(1.5, -2.0, 0.25);
  EXPECT_EQ(X.ToWorld(p), p);
  EXPECT_EQ(X.ToLocal(p), p);
}

TEST(Pose, StoresItsParametersExactly) {
  const Eigen::Vector3d r(0.1, -0.2, 0.3);
  const Eigen::Vector3d t(1.0, 2.0, -3.0);
  const Pose X(r, t);
  EXPECT_EQ(X.r(), r);
  EXPECT_EQ(X.t(), t);
  EXPECT_EQ(X.R(), Exp(r));
}

TEST(Pose, ToWorldIsRotationThenTranslation) {
  std::mt19937_64 rng(1);
  for (int i = 0; i < 1000; ++i) {
    const Pose X = RandomPose(rng);
    const Eigen::Vector3d p_L = RandomPoint(rng);
    const Eigen::Vector3d expected = Exp(X.r()) * p_L + X.t();
    EXPECT_LT((X.ToWorld(p_L) - expected).norm(), 16 * kEps * (1.0 + expected.norm()));
  }
}

TEST(Pose, ToLocalInvertsToWorld) {
  std::mt19937_64 rng(2);
  for (int i = 0; i < 2000; ++i) {
    const Pose X = RandomPose(rng);
    const Eigen::Vector3d p = RandomPoint(rng);
    const double scale = 1.0 + p.norm() + X.t().norm();
    EXPECT_LT((X.ToLocal(X.ToWorld(p)) - p).norm(), 16 * kEps * scale);
    EXPECT_LT((X.ToWorld(X.ToLocal(p)) - p).norm(), 16 * kEps * scale);
    EXPECT_LT((X.DirectionToLocal(X.DirectionToWorld(p)) - p).norm(), 16 * kEps * scale);
    // Directions ignore the translation.
    EXPECT_LT((X.DirectionToWorld(p) - X.R() * p).norm(), 16 * kEps * scale);
  }
}

TEST(Pose, CompositionAppliesRightThenLeft) {
  std::mt19937_64 rng(3);
  for (int i = 0; i < 2000; ++i) {
    const Pose X_WA = RandomPose(rng);
    const Pose X_AB = RandomPose(rng);
    const Pose X_WB = X_WA * X_AB;
    const Eigen::Vector3d p_B = RandomPoint(rng);
    const Eigen::Vector3d expected = X_WA.ToWorld(X_AB.ToWorld(p_B));
    EXPECT_LT((X_WB.ToWorld(p_B) - expected).norm(), 64 * kEps * (1.0 + expected.norm()));
    EXPECT_LT((X_WB.R() - X_WA.R() * X_AB.R()).norm(), 64 * kEps);
    EXPECT_LE(X_WB.r().norm(), M_PI + 1e-12);
  }
}

TEST(Pose, CompositionIsAssociative) {
  std::mt19937_64 rng(4);
  for (int i = 0; i < 500; ++i) {
    const Pose A = RandomPose(rng);
    const Pose B = RandomPose(rng);
    const Pose C = RandomPose(rng);
    const Pose left = (A * B) * C;
    const Pose right = A * (B * C);
    EXPECT_LT((left.R() - right.R()).norm(), 64 * kEps);
    EXPECT_LT((left.t() - right.t()).norm(), 64 * kEps * (1.0 + left.t().norm()));
  }
}

TEST(Pose, InverseComposesToIdentity) {
  std::mt19937_64 rng(5);
  for (int i = 0; i < 2000; ++i) {
    const Pose X = RandomPose(rng);
    const Pose inv = X.Inverse();
    for (const Pose& I : {X * inv, inv * X}) {
      EXPECT_LT((I.R() - Eigen::Matrix3d::Identity()).norm(), 64 * kEps);
      EXPECT_LT(I.t().norm(), 64 * kEps * (1.0 + X.t().norm()));
    }
    const Eigen::Vector3d p = RandomPoint(rng);
    EXPECT_LT((inv.ToWorld(p) - X.ToLocal(p)).norm(), 32 * kEps * (1.0 + p.norm() + X.t().norm()));
  }
}

TEST(Pose, FromRotationReproducesMatrixAndTranslation) {
  std::mt19937_64 rng(6);
  for (int i = 0; i < 1000; ++i) {
    const Pose X = RandomPose(rng);
    const Pose Y = Pose::FromRotation(X.R(), X.t());
    EXPECT_LT((Y.R() - X.R()).norm(), 64 * kEps);
    EXPECT_EQ(Y.t(), X.t());
    EXPECT_LE(Y.r().norm(), M_PI + 1e-12);
  }
  // Near the identity and at a half turn (the branch points of Log).
  for (double theta : {0.0, 1e-12, 1e-6, M_PI - 1e-9, M_PI}) {
    const Eigen::Vector3d r = theta * Eigen::Vector3d(2, -1, 2).normalized();
    const Pose Y = Pose::FromRotation(Exp(r), Eigen::Vector3d(1, 2, 3));
    EXPECT_LT((Y.R() - Exp(r)).norm(), 64 * kEps) << theta;
  }
}

TEST(Pose, NonFiniteInputThrowsNamingTheField) {
  const Eigen::Vector3d ok(0.1, 0.2, 0.3);
  for (double bad : {kNaN, kInf, -kInf}) {
    for (int i = 0; i < 3; ++i) {
      Eigen::Vector3d v = ok;
      v(i) = bad;
      const std::string index = "[" + std::to_string(i) + "]";
      const std::string r_msg = MessageOf([&] { Pose(v, ok); });
      EXPECT_NE(r_msg.find("Pose.r" + index), std::string::npos) << r_msg;
      EXPECT_NE(r_msg.find("must be finite"), std::string::npos) << r_msg;
      const std::string t_msg = MessageOf([&] { Pose(ok, v); });
      EXPECT_NE(t_msg.find("Pose.t" + index), std::string::npos) << t_msg;
      EXPECT_NE(t_msg.find("must be finite"), std::string::npos) << t_msg;
      const std::string ft_msg = MessageOf([&] { Pose::FromRotation(Exp(ok), v); });
      EXPECT_NE(ft_msg.find("Pose.t" + index), std::string::npos) << ft_msg;

      Eigen::Matrix3d R = Exp(ok);
      R(i, (i + 1) % 3) = bad;
      const std::string fr_msg = MessageOf([&] { Pose::FromRotation(R, ok); });
      EXPECT_NE(fr_msg.find("Pose.R"), std::string::npos) << fr_msg;
      EXPECT_NE(fr_msg.find("must be finite"), std::string::npos) << fr_msg;
    }
  }
}

}  // namespace
}  // namespace foothold

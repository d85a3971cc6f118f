#include "foothold/geometry/so3.h"

#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace foothold {
namespace {

constexpr double kEps = std::numeric_limits<double>::epsilon();

// The angles at which Exp, Log and ExpDerivative switch branches or lose precision.
const double kAngles[] = {0.0, 1e-12, 1e-6, 0.0999999, 0.1, 0.1000001, 1.0, M_PI - 1e-9, M_PI};

std::vector<Eigen::Vector3d> Axes() {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Eigen::Vector3d> axes = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                       Eigen::Vector3d::UnitZ(),
                                       Eigen::Vector3d(1, 1, 1).normalized()};
  for (int i = 0; i < 6; ++i) axes.push_back(Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized());
  return axes;
}

// The reference: Eigen's AngleAxis.
Eigen::Matrix3d Reference(const Eigen::Vector3d& r) {
  const double theta = r.norm();
  if (theta == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(theta, r / theta).toRotationMatrix();
}

TEST(So3, ExpMatchesAngleAxisAndIsARotation) {
  for (const Eigen::Vector3d& axis : Axes()) {
    for (double theta : kAngles) {
      const Eigen::Matrix3d R = Exp(theta * axis);
      EXPECT_LT((R - Reference(theta * axis)).norm(), 16 * kEps) << theta;
      EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 16 * kEps);
      EXPECT_NEAR(R.determinant(), 1.0, 16 * kEps);
    }
  }
}

TEST(So3, LogInvertsExpAtEveryBranch) {
  for (const Eigen::Vector3d& axis : Axes()) {
    for (double theta : kAngles) {
      const Eigen::Vector3d r = theta * axis;
      const Eigen::Vector3d back = Log(Exp(r));
      if (theta < M_PI - 1e-6) {
        EXPECT_LT((back - r).norm(), 64 * kEps) << "theta " << theta;
      } else {
        // Near pi the rotation vector is r or -r (up to the 2 pi wrap): compare rotations.
        EXPECT_NEAR(back.norm(), theta, 1e-7) << "theta " << theta;
        EXPECT_LT((Exp(back) - Exp(r)).norm(), 64 * kEps) << "theta " << theta;
      }
    }
  }
}

TEST(So3, LogNearPiKeepsTheAxis) {
  // acos((trace - 1)/2) would lose ~8 digits of the angle here; the quaternion route does not.
  const Eigen::Vector3d axis = Eigen::Vector3d(0.3, -0.5, 0.8).normalized();
  const Eigen::Vector3d r = (M_PI - 1e-9) * axis;
  const Eigen::Vector3d back = Log(Exp(r));
  EXPECT_LT((back - r).norm(), 1e-12);
}

TEST(So3, NormalizeWrapsLongRotationVectors) {
  const Eigen::Vector3d axis = Eigen::Vector3d(1, 2, 3).normalized();
  const Eigen::Vector3d r = (2 * M_PI + 0.5) * axis;
  const Eigen::Vector3d n = NormalizeRotationVector(r);
  EXPECT_LE(n.norm(), M_PI);
  EXPECT_LT((n - 0.5 * axis).norm(), 1e-12);
  EXPECT_LT((Exp(n) - Exp(r)).norm(), 1e-12);
}

TEST(So3, ExpDerivativeMatchesFiniteDifferences) {
  for (const Eigen::Vector3d& axis : Axes()) {
    for (double theta : kAngles) {
      const Eigen::Vector3d r = theta * axis;
      const auto d = ExpDerivative(r);
      const double h = 1e-6;
      for (int i = 0; i < 3; ++i) {
        const Eigen::Vector3d e = h * Eigen::Vector3d::Unit(i);
        const Eigen::Matrix3d fd = (Exp(r + e) - Exp(r - e)) / (2 * h);
        EXPECT_LT((d[static_cast<std::size_t>(i)] - fd).norm(), 1e-9)
            << "theta " << theta << " i " << i;
      }
    }
  }
}

TEST(So3, ExpDerivativeAtZeroIsTheGenerators) {
  const auto d = ExpDerivative(Eigen::Vector3d::Zero());
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT((d[static_cast<std::size_t>(i)] - Hat(Eigen::Vector3d::Unit(i))).norm(), kEps);
  }
}

}  // namespace
}  // namespace foothold

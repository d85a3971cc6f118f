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

// Found by fuzz/contact_fuzzer.cpp: for |r| above ~1e154, [r]x^2 overflowed and Exp gave NaN (a
// patch with r = (1e300, 0, 0) had a NaN rotation). Any finite r now gives a rotation.
TEST(So3, ExpOfHugeRotationVectorsIsARotation) {
  for (const double a : {1e100, 1e154, 1e200, 1e300, 1.7e308}) {
    for (const Eigen::Vector3d& axis :
         {Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(1, 1, 1)}) {
      const Eigen::Vector3d r = a * axis;  // (1, 1, 1) * 1.7e308 has a norm beyond double
      const Eigen::Matrix3d R = Exp(r);
      ASSERT_TRUE(R.allFinite()) << a;
      EXPECT_LT((R.transpose() * R - Eigen::Matrix3d::Identity()).norm(), 1e-14) << a;
      EXPECT_NEAR(R.determinant(), 1.0, 1e-14) << a;
      EXPECT_LT((R * axis.normalized() - axis.normalized()).norm(), 1e-14) << a;  // the axis
    }
  }
  // A single-axis r keeps its exact angle: the double 1e300 taken modulo 2 pi by std::cos/sin.
  const Eigen::Matrix3d R = Exp(Eigen::Vector3d(0, 0, 1e300));
  EXPECT_NEAR(R(0, 0), std::cos(1e300), 1e-15);
  EXPECT_NEAR(R(1, 0), std::sin(1e300), 1e-15);
}

}  // namespace
}  // namespace foothold

#include "foothold/fitting/quadric_model.h"

#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "foothold/geometry/so3.h"
#include "foothold/patch/sampling.h"
#include "support/random_patch.h"

namespace foothold {
namespace {

// Rotation angles at the branch points of Exp and its derivative (so3.h) and beyond.
const double kAngles[] = {0.0, 1e-9, 0.05, 0.0999999, 0.1000001, 1.0, 3.0};

QuadricVector RandomParameters(double angle, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  QuadricVector b;
  b.head<3>() = 10.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  b.segment<3>(3) = angle * Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
  b.tail<3>() = 0.5 * Eigen::Vector3d(u(rng), u(rng), u(rng));
  return b;
}

Eigen::Vector3d RandomPoint(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  return Eigen::Vector3d(u(rng), u(rng), u(rng));
}

TEST(QuadricModel, JacobianMatchesCentralDifferences) {
  std::mt19937_64 rng(11);
  double worst = 0.0;
  for (double angle : kAngles) {
    for (int trial = 0; trial < 200; ++trial) {
      const QuadricVector b = RandomParameters(angle, rng);
      const Eigen::Vector3d p = RandomPoint(rng);
      QuadricJacobian J;
      QuadricResidual(b, p, &J);
      for (int i = 0; i < 9; ++i) {
        const double h = 1e-6;
        QuadricVector plus = b;
        QuadricVector minus = b;
        plus(i) += h;
        minus(i) -= h;
        const double fd = (QuadricResidual(plus, p) - QuadricResidual(minus, p)) / (2.0 * h);
        const double error = std::abs(J(i) - fd) / (1.0 + std::abs(fd));
        worst = std::max(worst, error);
        ASSERT_LT(error, 1e-7) << "angle " << angle << " parameter " << i;
      }
    }
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
}

// b of a patch's surface in the world frame.
QuadricVector ParametersOf(const Patch& patch) {
  QuadricVector b;
  const Eigen::Vector2d k = patch.k();
  switch (patch.surface()) {
    case SurfaceType::kSphere:
      b.head<3>() = Eigen::Vector3d::Constant(k.x());
      break;
    case SurfaceType::kCylinder:
      b.head<3>() = Eigen::Vector3d(0.0, k.y(), k.y());
      break;
    default:
      b.head<3>() = Eigen::Vector3d(k.x(), k.y(), 0.0);
  }
  b.segment<3>(3) = patch.pose().r();
  b.tail<3>() = patch.pose().t();
  return b;
}

TEST(QuadricModel, VanishesOnEveryPatchSurfaceAndMeasuresDistanceOffIt) {
  std::mt19937_64 rng(12);
  for (const Patch& patch : test::RandomPatches(20, rng)) {
    const QuadricVector b = ParametersOf(patch);
    const double scale = patch.boundary().CircumscribedRadius();
    for (const Eigen::Vector2d& u : SampleBoundaryUniform(patch.boundary(), 20, rng)) {
      const Eigen::Vector3d p = patch.SurfacePointWorld(u);
      if (!p.allFinite()) continue;
      const double f = QuadricResidual(b, p);
      // f is quadratic in the coordinates: its rounding grows with |k| |p - c|^2 and |p - c|.
      const double tolerance = 1e-13 * (1.0 + b.head<3>().cwiseAbs().maxCoeff() * scale) *
                               (1.0 + patch.pose().t().norm());
      ASSERT_NEAR(f, 0.0, tolerance) << ToString(patch.surface());
    }
    // Off the surface: exact forms.
    const double e = 0.01 * scale;
    if (IsParaboloid(patch.surface())) {
      // A vertical offset e above (u, zl(u)): f = -2 e.
      const Eigen::Vector2d u = 0.3 * SampleBoundaryUniform(patch.boundary(), 1, rng)[0];
      const Eigen::Vector3d p =
          patch.pose().ToWorld(patch.SurfacePointLocal(u) + e * Eigen::Vector3d::UnitZ());
      EXPECT_NEAR(QuadricResidual(b, p), -2.0 * e, 1e-12 * (1.0 + patch.pose().t().norm()));
    } else {
      // A signed distance e along the surface normal: f = -2 e (1 - k e / 2).
      const Eigen::Vector2d u = 0.3 * SampleBoundaryUniform(patch.boundary(), 1, rng)[0];
      const double k = patch.k().y();
      const Eigen::Vector3d p = patch.SurfacePointWorld(u) + e * patch.NormalWorld(u);
      EXPECT_NEAR(QuadricResidual(b, p), -2.0 * e * (1.0 - 0.5 * k * e),
                  1e-11 * (1.0 + patch.pose().t().norm()))
          << ToString(patch.surface());
      // The first-order distance: -e (1 - k e/2) / (1 - k e).
      EXPECT_NEAR(QuadricFirstOrderDistance(b, p), -e * (1.0 - 0.5 * k * e) / (1.0 - k * e),
                  1e-11 * (1.0 + patch.pose().t().norm()));
    }
  }
}

TEST(QuadricModel, FirstOrderDistanceToAPlaneIsExact) {
  std::mt19937_64 rng(13);
  for (int trial = 0; trial < 100; ++trial) {
    QuadricVector b = RandomParameters(1.0, rng);
    b.head<3>().setZero();
    const Eigen::Vector3d p = RandomPoint(rng);
    const Eigen::Vector3d n = Exp(b.segment<3>(3)).col(2);
    EXPECT_NEAR(QuadricFirstOrderDistance(b, p), -n.dot(p - b.tail<3>()), 1e-15);
  }
}

struct Reference {
  double cost = 0.0;
  Eigen::MatrixXd H;
  Eigen::VectorXd g;
  Eigen::MatrixXd information;
  double ssr = 0.0;
  double distances = 0.0;
};

// Sums from QuadricResidual's reference Jacobian, J_a = J_b G.
Reference Sums(std::span<const Eigen::Vector3d> points, const QuadricVector& b0,
               const QuadricMap& G, const LmVector& a, RobustLoss loss, double scale) {
  const QuadricVector b = b0 + G * a;
  Reference r;
  const int p = static_cast<int>(G.cols());
  r.H = Eigen::MatrixXd::Zero(p, p);
  r.g = Eigen::VectorXd::Zero(p);
  r.information = Eigen::MatrixXd::Zero(p, p);
  for (const Eigen::Vector3d& point : points) {
    QuadricJacobian J;
    const double f = QuadricResidual(b, point, &J);
    const Eigen::RowVectorXd Ja = J * G;
    const LossValue v = EvaluateLoss(loss, scale, f * f);
    r.cost += 0.5 * v.rho;
    r.H += v.d_rho * Ja.transpose() * Ja;
    r.g += v.d_rho * f * Ja.transpose();
    r.information += Ja.transpose() * Ja;
    r.ssr += f * f;
    const double d = QuadricFirstOrderDistance(b, point);
    r.distances += d * d;
  }
  return r;
}

double RelativeError(const Eigen::MatrixXd& value, const Eigen::MatrixXd& reference) {
  return (value - reference).norm() / std::max(reference.norm(), 1e-300);
}

TEST(QuadricProblem, LinearizeMatchesTheReferenceJacobianForEveryLossAndEvaluation) {
  std::mt19937_64 rng(14);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 60; ++trial) {
    const int p = 1 + trial % kMaxLmParameters;
    QuadricMap G(9, p);
    for (int i = 0; i < 9; ++i) {
      for (int j = 0; j < p; ++j) G(i, j) = u(rng);
    }
    const QuadricVector b0 = RandomParameters(kAngles[trial % 7], rng);
    LmVector a(p);
    for (int j = 0; j < p; ++j) a(j) = 0.1 * u(rng);
    std::vector<Eigen::Vector3d> points;
    for (int i = 0; i < 50; ++i) points.push_back(RandomPoint(rng));
    const QuadricMoments moments(points);
    for (RobustLoss loss : {RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kCauchy}) {
      const double scale = 0.5;
      const Reference ref = Sums(points, b0, G, a, loss, scale);
      for (QuadricEvaluation evaluation :
           {QuadricEvaluation::kAuto, QuadricEvaluation::kPerPoint}) {
        const QuadricProblem problem(points, b0, G, loss, scale,
                                     trial % 2 == 0 ? &moments : nullptr, evaluation);
        LmMatrix H;
        LmVector g;
        const double cost = problem.Linearize(a, &H, &g);
        EXPECT_NEAR(cost, ref.cost, 1e-10 * ref.cost);
        EXPECT_LT(RelativeError(H, ref.H), 1e-10) << "loss " << ToString(loss);
        EXPECT_LT(RelativeError(g, ref.g), 1e-10) << "loss " << ToString(loss);
        const QuadricStatistics s = problem.Statistics(a);
        EXPECT_LT(RelativeError(s.information, ref.information), 1e-10);
        EXPECT_NEAR(s.sum_squared_residuals, ref.ssr, 1e-12 * ref.ssr);
        EXPECT_NEAR(s.sum_squared_distances, ref.distances, 1e-12 * ref.distances);
        EXPECT_EQ(s.count, 50);
        if (loss == RobustLoss::kNone) {
          EXPECT_NEAR(s.sum_squared_influence, ref.ssr, 1e-12 * ref.ssr);
          EXPECT_DOUBLE_EQ(s.sum_influence_slope, 50.0);
        }
        // Without the information matrix: the same sums, bit for bit, and no matrix.
        const QuadricStatistics sums = problem.Statistics(a, false);
        EXPECT_EQ(sums.information.size(), 0);
        EXPECT_EQ(sums.sum_squared_residuals, s.sum_squared_residuals);
        EXPECT_EQ(sums.sum_squared_influence, s.sum_squared_influence);
        EXPECT_EQ(sums.sum_influence_slope, s.sum_influence_slope);
        EXPECT_EQ(sums.sum_squared_distances, s.sum_squared_distances);
        EXPECT_EQ(sums.count, s.count);
      }
    }
  }
}

TEST(QuadricProblem, MomentsStayAccurateForAnExactFit) {
  // On noise-free points the moments give a cost at the rounding level of the sums' terms
  // (eps times the cost the same terms would have without cancellation), never a negative one.
  std::mt19937_64 rng(15);
  for (const Patch& patch : test::RandomPatches(3, rng)) {
    std::vector<Eigen::Vector3d> points;
    for (const Eigen::Vector3d& p : SampleUniform(patch, 100, rng)) {
      if (p.allFinite()) points.push_back(p - patch.pose().t());
    }
    QuadricVector b0 = ParametersOf(patch);
    b0.tail<3>().setZero();
    QuadricMap G = QuadricMap::Zero(9, 1);
    G(0, 0) = 1.0;
    const QuadricProblem problem(points, b0, G);
    LmMatrix H;
    LmVector g;
    LmVector a = LmVector::Zero(1);
    const double cost = problem.Linearize(a, &H, &g);
    double terms = 0.0;
    for (const Eigen::Vector3d& p : points) {
      const double t = b0.head<3>().cwiseAbs().maxCoeff() * p.squaredNorm() + 2.0 * p.norm();
      terms += 0.5 * t * t;
    }
    EXPECT_GE(cost, 0.0);
    EXPECT_LT(cost, 1e-13 * terms);
    // The per-point evaluation is exact to rounding of each residual.
    const QuadricProblem per_point(points, b0, G, RobustLoss::kNone, 1.0, nullptr,
                                   QuadricEvaluation::kPerPoint);
    EXPECT_LT(per_point.Linearize(a, &H, &g), 1e-24 * terms);
  }
}

TEST(QuadricProblem, RejectsInvalidConstruction) {
  std::vector<Eigen::Vector3d> points(3, Eigen::Vector3d::Zero());
  const QuadricVector b0 = QuadricVector::Zero();
  EXPECT_THROW(QuadricProblem(points, b0, QuadricMap(9, 0)), std::invalid_argument);
  QuadricMap G = QuadricMap::Identity(9, 3);
  QuadricVector bad = b0;
  bad(4) = std::nan("");
  EXPECT_THROW(QuadricProblem(points, bad, G), std::invalid_argument);
  QuadricMap bad_G = G;
  bad_G(2, 1) = INFINITY;
  EXPECT_THROW(QuadricProblem(points, b0, bad_G), std::invalid_argument);
  EXPECT_THROW(QuadricProblem(points, b0, G, RobustLoss::kCauchy, 0.0), std::invalid_argument);
  EXPECT_THROW(QuadricProblem(points, b0, G, RobustLoss::kHuber, -1.0), std::invalid_argument);
  const std::vector<Eigen::Vector3d> other(4, Eigen::Vector3d::Ones());
  const QuadricMoments moments(other);
  try {
    QuadricProblem(points, b0, G, RobustLoss::kNone, 1.0, &moments);
    ADD_FAILURE() << "mismatched moments accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("QuadricProblem.moments.count"), std::string::npos);
  }
}

TEST(RobustLoss, DerivativesMatchFiniteDifferences) {
  for (RobustLoss loss : {RobustLoss::kNone, RobustLoss::kHuber, RobustLoss::kCauchy}) {
    for (double s : {1e-4, 0.1, 0.8, 1.5, 10.0, 1e3}) {
      const double b = 1.1;
      const double h = 1e-6 * s;
      const LossValue v = EvaluateLoss(loss, b, s);
      const LossValue plus = EvaluateLoss(loss, b, s + h);
      const LossValue minus = EvaluateLoss(loss, b, s - h);
      EXPECT_NEAR(v.d_rho, (plus.rho - minus.rho) / (2 * h), 1e-6 * (1 + std::abs(v.d_rho)));
      EXPECT_NEAR(v.dd_rho, (plus.d_rho - minus.d_rho) / (2 * h), 1e-5 * (1 + std::abs(v.dd_rho)));
      // rho(s) <= s, with equality near zero.
      EXPECT_LE(v.rho, s * (1 + 1e-15));
    }
    EXPECT_DOUBLE_EQ(EvaluateLoss(loss, 1.0, 0.0).d_rho, 1.0);
    EXPECT_EQ(RobustLossFromString(ToString(loss)), loss);
  }
  EXPECT_THROW(RobustLossFromString("tukey"), std::invalid_argument);
}

}  // namespace
}  // namespace foothold

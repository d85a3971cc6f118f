#include "foothold/fitting/levenberg_marquardt.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/QR>

namespace foothold {
namespace {

// Least squares from residuals and their Jacobian, for the test problems below.
template <class Residuals>
struct LeastSquares {
  Residuals residuals;  // void(const LmVector& a, Eigen::VectorXd* f, Eigen::MatrixXd* J)
  mutable int evaluations = 0;

  double Linearize(const LmVector& a, LmMatrix* H, LmVector* g) const {
    ++evaluations;
    Eigen::VectorXd f;
    Eigen::MatrixXd J;
    residuals(a, &f, &J);
    *H = J.transpose() * J;
    *g = J.transpose() * f;
    return 0.5 * f.squaredNorm();
  }
};

template <class Residuals>
LeastSquares<Residuals> MakeProblem(Residuals r) {
  return LeastSquares<Residuals>{r};
}

// Rosenbrock as least squares: f = (10 (y - x^2), 1 - x), minimum 0 at (1, 1).
auto Rosenbrock() {
  return MakeProblem([](const LmVector& a, Eigen::VectorXd* f, Eigen::MatrixXd* J) {
    f->resize(2);
    J->resize(2, 2);
    (*f) << 10.0 * (a(1) - a(0) * a(0)), 1.0 - a(0);
    (*J) << -20.0 * a(0), 10.0, -1.0, 0.0;
  });
}

TEST(LevenbergMarquardt, SolvesRosenbrockFromTheClassicStart) {
  const auto problem = Rosenbrock();
  LmVector a(2);
  a << -1.2, 1.0;
  const LmSummary s = SolveLevenbergMarquardt(problem, &a, LmOptions{});
  EXPECT_TRUE(IsConverged(s.termination)) << ToString(s.termination);
  EXPECT_NEAR(a(0), 1.0, 1e-6);
  EXPECT_NEAR(a(1), 1.0, 1e-6);
  EXPECT_NEAR(s.initial_cost, 0.5 * (4.4 * 4.4 + 2.2 * 2.2), 1e-12);
  EXPECT_LT(s.final_cost, 1e-12);
  EXPECT_LE(s.accepted_steps, s.iterations);
  // Each step costs at most one evaluation (plus the one at the start).
  EXPECT_LE(problem.evaluations, s.iterations + 1);
}

TEST(LevenbergMarquardt, ReachesALinearProblemsSolution) {
  // f = A a - y with a full-rank A: one Gauss-Newton step is exact.
  Eigen::Matrix<double, 4, 3> A;
  A << 1, 2, 0, 0, 1, 1, 3, 0, 1, 1, 1, 1;
  Eigen::Vector4d y(1, -2, 0.5, 3);
  const auto problem = MakeProblem([&](const LmVector& a, Eigen::VectorXd* f, Eigen::MatrixXd* J) {
    *f = A * a - y;
    *J = A;
  });
  LmVector a = LmVector::Zero(3);
  LmOptions o;
  o.function_tolerance = 1e-15;
  const LmSummary s = SolveLevenbergMarquardt(problem, &a, o);
  const Eigen::Vector3d expected = A.colPivHouseholderQr().solve(y);
  EXPECT_LT((a - expected).norm(), 1e-9);
  EXPECT_TRUE(IsConverged(s.termination));
  EXPECT_LE(s.iterations, 6);
}

TEST(LevenbergMarquardt, EveryStoppingTestIsReachable) {
  LmVector a(2);
  {  // A constant residual: F > 0 with a zero gradient.
    const auto problem = MakeProblem([](const LmVector&, Eigen::VectorXd* f, Eigen::MatrixXd* J) {
      *f = Eigen::VectorXd::Ones(2);
      *J = Eigen::MatrixXd::Zero(2, 2);
    });
    a << 1.0, 2.0;
    LmOptions o;
    o.gradient_tolerance = 0.0;
    EXPECT_EQ(SolveLevenbergMarquardt(problem, &a, o).termination,
              LmTermination::kGradientTolerance);
  }
  const auto problem = Rosenbrock();
  {
    a << -1.2, 1.0;
    LmOptions o;
    o.max_iterations = 1;
    const LmSummary s = SolveLevenbergMarquardt(problem, &a, o);
    EXPECT_EQ(s.termination, LmTermination::kMaxIterations);
    EXPECT_EQ(s.iterations, 1);
  }
  {
    a << -1.2, 1.0;
    LmOptions o;
    o.function_tolerance = 0.5;  // the first accepted step decreases F by less than half
    o.gradient_tolerance = 0.0;
    EXPECT_EQ(SolveLevenbergMarquardt(problem, &a, o).termination,
              LmTermination::kFunctionTolerance);
  }
  {
    a << -1.2, 1.0;
    LmOptions o;
    o.function_tolerance = 0.0;
    o.gradient_tolerance = 0.0;
    o.parameter_tolerance = 1e-3;
    EXPECT_EQ(SolveLevenbergMarquardt(problem, &a, o).termination,
              LmTermination::kParameterTolerance);
  }
  {
    // Residuals that vanish exactly at the solution reached in one step.
    const auto linear = MakeProblem([](const LmVector& v, Eigen::VectorXd* f, Eigen::MatrixXd* J) {
      *f = v;
      *J = Eigen::MatrixXd::Identity(2, 2);
    });
    a << 0.5, -0.25;  // exactly representable, and so is every step
    LmOptions o;
    o.gradient_tolerance = 0.0;
    o.function_tolerance = 0.0;
    o.parameter_tolerance = 0.0;
    o.initial_lambda = std::numeric_limits<double>::min();
    EXPECT_EQ(SolveLevenbergMarquardt(linear, &a, o).termination, LmTermination::kZeroCost);
  }
}

TEST(LevenbergMarquardt, ANonFiniteStartIsANumericalFailure) {
  const auto problem = MakeProblem([](const LmVector& a, Eigen::VectorXd* f, Eigen::MatrixXd* J) {
    *f = Eigen::VectorXd::Constant(1, std::sqrt(a(0)));
    *J = Eigen::MatrixXd::Constant(1, 1, 0.5 / std::sqrt(a(0)));
  });
  LmVector a(1);
  a << -1.0;
  const LmSummary s = SolveLevenbergMarquardt(problem, &a, LmOptions{});
  EXPECT_EQ(s.termination, LmTermination::kNumericalFailure);
  EXPECT_FALSE(IsConverged(s.termination));
  EXPECT_EQ(a(0), -1.0);
}

TEST(LevenbergMarquardt, RejectsStepsIntoNonFiniteCost) {
  // f = sqrt(a) - 0.5 is only defined for a >= 0; the first Gauss-Newton step from a = 4 goes
  // below zero (to a ~ -2), which must be rejected, not accepted.
  const auto problem = MakeProblem([](const LmVector& a, Eigen::VectorXd* f, Eigen::MatrixXd* J) {
    *f = Eigen::VectorXd::Constant(1, std::sqrt(a(0)) - 0.5);
    *J = Eigen::MatrixXd::Constant(1, 1, 0.5 / std::sqrt(a(0)));
  });
  LmVector a(1);
  a << 4.0;
  LmOptions o;
  o.initial_lambda = 1e-12;
  const LmSummary s = SolveLevenbergMarquardt(problem, &a, o);
  EXPECT_TRUE(IsConverged(s.termination));
  EXPECT_NEAR(a(0), 0.25, 1e-8);
  EXPECT_LT(s.accepted_steps, s.iterations);
}

TEST(LevenbergMarquardt, AZeroColumnStaysPutInsteadOfBreakingTheSolve) {
  // The second parameter does not affect the residual (a gauge): the floored damping keeps the
  // system solvable and the parameter at its start.
  const auto problem = MakeProblem([](const LmVector& a, Eigen::VectorXd* f, Eigen::MatrixXd* J) {
    f->resize(2);
    J->resize(2, 2);
    (*f) << a(0) - 3.0, 2.0 * (a(0) - 3.0);
    (*J) << 1.0, 0.0, 2.0, 0.0;
  });
  LmVector a(2);
  a << 0.0, 7.0;
  LmOptions o;
  o.function_tolerance = 1e-15;
  o.parameter_tolerance = 1e-15;
  const LmSummary s = SolveLevenbergMarquardt(problem, &a, o);
  EXPECT_TRUE(IsConverged(s.termination));
  EXPECT_NEAR(a(0), 3.0, 1e-9);
  EXPECT_EQ(a(1), 7.0);
}

TEST(LevenbergMarquardt, InvalidOptionsThrowNamingTheField) {
  const auto problem = Rosenbrock();
  LmVector a(2);
  a << 0.0, 0.0;
  const auto expect_throw = [&](LmOptions o, const std::string& field) {
    try {
      SolveLevenbergMarquardt(problem, &a, o);
      ADD_FAILURE() << field << " was accepted";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
    }
  };
  LmOptions o;
  o.max_iterations = 0;
  expect_throw(o, "LmOptions.max_iterations");
  o = {};
  o.function_tolerance = -1.0;
  expect_throw(o, "LmOptions.function_tolerance");
  o = {};
  o.parameter_tolerance = std::numeric_limits<double>::quiet_NaN();
  expect_throw(o, "LmOptions.parameter_tolerance");
  o = {};
  o.gradient_tolerance = std::numeric_limits<double>::infinity();
  expect_throw(o, "LmOptions.gradient_tolerance");
  o = {};
  o.initial_lambda = 0.0;
  expect_throw(o, "LmOptions.initial_lambda");
  LmVector empty(0);
  EXPECT_THROW(SolveLevenbergMarquardt(problem, &empty, LmOptions{}), std::invalid_argument);
}

TEST(LevenbergMarquardt, TerminationNames) {
  EXPECT_EQ(ToString(LmTermination::kGradientTolerance), "gradient_tolerance");
  EXPECT_EQ(ToString(LmTermination::kZeroCost), "zero_cost");
  EXPECT_EQ(ToString(LmTermination::kParameterTolerance), "parameter_tolerance");
  EXPECT_EQ(ToString(LmTermination::kFunctionTolerance), "function_tolerance");
  EXPECT_EQ(ToString(LmTermination::kMaxIterations), "max_iterations");
  EXPECT_EQ(ToString(LmTermination::kNumericalFailure), "numerical_failure");
}

}  // namespace
}  // namespace foothold

// A small dense Levenberg-Marquardt solver for least-squares problems with at most
// kMaxLmParameters parameters (TinySolver-style: Eigen only, header-only, and no heap allocation
// during the solve: every vector and matrix has a fixed maximum size).
//
// The problem minimises F(a) = (1/2) sum_i rho(f_i(a)^2). Each iteration solves the damped
// Gauss-Newton system with Marquardt's scaling
//
//     (H + lambda D) delta = -g,   H = sum_i w_i J_i^T J_i,  g = sum_i w_i f_i J_i^T,
//     D = diag(H) clamped below at kMinRelativeDiagonal * max diag(H)
//
// by Cholesky, and accepts the step when its gain ratio q = (F - F_new) / L (L the decrease
// predicted by the linear model) is at least kMinGainRatio = 1e-3 (Ceres' min_relative_decrease:
// a step that realises almost none of its promise is a sign of nonlinearity, not progress).
// lambda follows Nielsen's rule (Madsen,
// Nielsen and Tingleff, "Methods for Non-Linear Least Squares Problems", 2nd ed., 2004, Eq. 3.16,
// http://www2.imm.dtu.dk/pubdb/pubs/3215-full.html): after an accepted step
// lambda *= max(1/3, 1 - (2q - 1)^3) and nu = 2; after a rejected step lambda *= nu, nu *= 2.
//
// Stopping tests (the first that holds ends the solve):
//  kZeroCost            F == 0                                            (exact fit)
//  kGradientTolerance   max_i |g_i| <= gradient_tolerance                 (before a step)
//  kParameterTolerance  |delta| <= parameter_tolerance (|a| + parameter_tolerance)
//  kFunctionTolerance   an accepted step has max(F_old - F_new, L) <= function_tolerance F_old
//                       (both the realised and the predicted decrease small)
//  kMaxIterations       max_iterations steps (accepted or rejected) were tried
//  kNumericalFailure    F (or H, g) is not finite at the starting point
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string_view>

#include <Eigen/Cholesky>
#include <Eigen/Core>

#include "foothold/common/error.h"

namespace foothold {

inline constexpr int kMaxLmParameters = 9;

/// A parameter vector of runtime size <= kMaxLmParameters, stored without heap allocation.
using LmVector = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kMaxLmParameters, 1>;
/// A square matrix of runtime size <= kMaxLmParameters, stored without heap allocation.
using LmMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor,
                               kMaxLmParameters, kMaxLmParameters>;

enum class LmTermination {
  kGradientTolerance,
  kZeroCost,
  kParameterTolerance,
  kFunctionTolerance,
  kMaxIterations,
  kNumericalFailure,
};

/// "gradient_tolerance", "zero_cost", "parameter_tolerance", "function_tolerance",
/// "max_iterations" or "numerical_failure".
std::string_view ToString(LmTermination termination);

/// True for the tolerance tests and kZeroCost (the solve reached a minimum).
inline bool IsConverged(LmTermination t) {
  return t != LmTermination::kMaxIterations && t != LmTermination::kNumericalFailure;
}

struct LmOptions {
  /// Steps tried (accepted or rejected), >= 1.
  int max_iterations = 100;
  /// Relative cost decrease of an accepted step below which the solve stops, >= 0.
  double function_tolerance = 1e-6;
  /// Relative step length below which the solve stops, >= 0.
  double parameter_tolerance = 1e-8;
  /// Largest gradient entry (cost units per parameter unit) below which the solve stops, >= 0.
  double gradient_tolerance = 1e-10;
  /// lambda at the start, > 0 (relative to diag(H)).
  double initial_lambda = 1e-4;
};

/// @throws std::invalid_argument naming the field, value and rule when an option is out of range.
void Validate(const LmOptions& options);

struct LmSummary {
  LmTermination termination = LmTermination::kNumericalFailure;
  /// Steps tried: accepted, rejected, and a last one too short to try (kParameterTolerance).
  int iterations = 0;
  int accepted_steps = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
};

namespace internal {
inline constexpr double kMinRelativeDiagonal = 1e-12;
inline constexpr double kMinGainRatio = 1e-3;
}  // namespace internal

/// Minimises the cost of `problem` from `*a` (updated in place to the solution).
///
/// `Problem` provides, for a parameter vector of size a->size():
///   double Linearize(const LmVector& a, LmMatrix* H, LmVector* g) const;
/// returning F(a) (a non-finite F marks a not allowed) and filling the Gauss-Newton matrix H and
/// the gradient g. Each step linearizes at its candidate point, so an accepted step costs one
/// evaluation.
/// @throws std::invalid_argument for invalid options or a->size() outside [1, kMaxLmParameters].
template <class Problem>
LmSummary SolveLevenbergMarquardt(const Problem& problem, LmVector* a, const LmOptions& options) {
  Validate(options);
  const Eigen::Index p = a->size();
  RequireValue(p >= 1 && p <= kMaxLmParameters, "SolveLevenbergMarquardt: a.size", p,
               "must be in [1, kMaxLmParameters = 9]");
  LmMatrix H(p, p);
  LmVector g(p);
  LmSummary summary;
  double cost = problem.Linearize(*a, &H, &g);
  summary.initial_cost = cost;
  summary.final_cost = cost;
  if (!std::isfinite(cost) || !H.allFinite() || !g.allFinite()) {
    summary.termination = LmTermination::kNumericalFailure;
    return summary;
  }
  double lambda = options.initial_lambda;
  double nu = 2.0;
  LmMatrix A(p, p);
  LmMatrix H_new(p, p);
  LmVector g_new(p);
  LmVector delta(p);
  LmVector candidate(p);
  LmVector damping(p);
  while (true) {
    if (cost == 0.0) {
      summary.termination = LmTermination::kZeroCost;
      return summary;
    }
    if (g.template lpNorm<Eigen::Infinity>() <= options.gradient_tolerance) {
      summary.termination = LmTermination::kGradientTolerance;
      return summary;
    }
    if (summary.iterations >= options.max_iterations) {
      summary.termination = LmTermination::kMaxIterations;
      return summary;
    }
    ++summary.iterations;
    // Marquardt's scaling, floored so that a zero column (a gauge direction) stays damped.
    const double floor = internal::kMinRelativeDiagonal *
                         std::max(H.diagonal().maxCoeff(), std::numeric_limits<double>::min());
    damping = lambda * H.diagonal().cwiseMax(floor);
    A = H;
    A.diagonal() += damping;
    const Eigen::LLT<LmMatrix> llt(A);
    bool solved = llt.info() == Eigen::Success;
    if (solved) {
      delta = llt.solve(-g);
      solved = delta.allFinite();
    }
    if (!solved) {
      lambda *= nu;
      nu *= 2.0;
      continue;
    }
    if (delta.norm() <= options.parameter_tolerance * (a->norm() + options.parameter_tolerance)) {
      summary.termination = LmTermination::kParameterTolerance;
      return summary;
    }
    candidate = *a + delta;
    const double new_cost = problem.Linearize(candidate, &H_new, &g_new);
    // The decrease the linear model predicts: -g.delta - delta.H.delta / 2
    // = delta.(lambda D delta - g) / 2, since (H + lambda D) delta = -g.
    const double predicted = 0.5 * delta.dot(damping.cwiseProduct(delta) - g);
    const bool finite = std::isfinite(new_cost) && H_new.allFinite() && g_new.allFinite();
    const double gain = predicted > 0.0 ? (cost - new_cost) / predicted : 0.0;
    if (finite && new_cost < cost && gain >= internal::kMinGainRatio) {
      const double decrease = cost - new_cost;
      const double old_cost = cost;
      *a = candidate;
      cost = new_cost;
      H = H_new;
      g = g_new;
      summary.final_cost = cost;
      ++summary.accepted_steps;
      const double t = 2.0 * gain - 1.0;
      lambda *= std::max(1.0 / 3.0, 1.0 - t * t * t);
      nu = 2.0;
      if (std::max(decrease, predicted) <= options.function_tolerance * old_cost) {
        summary.termination = LmTermination::kFunctionTolerance;
        return summary;
      }
    } else {
      lambda *= nu;
      nu *= 2.0;
    }
  }
}

}  // namespace foothold

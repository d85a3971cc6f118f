#include "foothold/fitting/surface_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <Eigen/Cholesky>

#include "foothold/fitting/quadric_model.h"
#include "foothold/geometry/so3.h"
#include "height_field.h"
#include "point_preparation.h"
#include "surface_canonical.h"
#include "surface_models.h"

namespace foothold {
namespace {

using internal::CircularSetup;
using internal::CylinderSetup;
using internal::CylindricSetup;
using internal::Decide;
using internal::Decisions;
using internal::Finalize;
using internal::FinalSurface;
using internal::Full;
using internal::HeightField;
using internal::IsValidSurface;
using internal::Model;
using internal::NumParameters;
using internal::ParaboloidSetup;
using internal::PlaneSetup;
using internal::PreparedPoints;
using internal::RefitSetup;
using internal::Setup;
using internal::SmallCurvatureAlongX;
using internal::SphereSetup;
using internal::Tangent;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// ---- Solving ----

struct LossContext {
  RobustLoss loss = RobustLoss::kNone;
  // The loss scale on f (= 2 b, b in meters of distance); 0 until known.
  double scale_f = 0.0;
};

struct Solution {
  Setup setup;
  LmVector a;
  LmSummary summary;
};

LmOptions SolverOptions(const FitOptions& o) {
  LmOptions lm;
  lm.max_iterations = o.max_iterations;
  lm.function_tolerance = o.function_tolerance;
  lm.parameter_tolerance = o.parameter_tolerance;
  lm.gradient_tolerance = o.gradient_tolerance;
  return lm;
}

// b = c sigma, sigma = 1.4826 median |d_i| (the MAD of Gaussian noise), returned as a scale on f.
double AutoScale(std::span<const Eigen::Vector3d> p_P, const QuadricVector& b, RobustLoss loss) {
  std::vector<double> d;
  d.reserve(p_P.size());
  for (const Eigen::Vector3d& p : p_P) d.push_back(std::abs(QuadricFirstOrderDistance(b, p)));
  const auto middle = d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2);
  std::nth_element(d.begin(), middle, d.end());
  const double sigma = 1.4826 * std::max(*middle, 1e-9);
  const double c = loss == RobustLoss::kHuber ? 1.345 : 2.385;
  return 2.0 * c * sigma;
}

// kAuto solves the sphere and cylinder candidates to this relative cost decrease, in at most
// this many steps, first (enough to rank them: from the paraboloid's start the right model
// converges in 2-4 steps, while a wrong one can crawl, e.g. a cylinder's axis on a round bowl,
// where the Gauss-Newton steps stay half as long as the best ones), and the winner to the
// options' tolerances.
constexpr double kCandidateFunctionTolerance = 1e-3;
constexpr int kCandidateMaxIterations = 10;

Solution Solve(const Setup& setup, std::span<const Eigen::Vector3d> p_P,
               const QuadricMoments& moments, const FitOptions& o, LossContext* ctx,
               int* iterations, bool candidate = false) {
  LmOptions lm = SolverOptions(o);
  if (candidate) {
    lm.function_tolerance = std::max(lm.function_tolerance, kCandidateFunctionTolerance);
    lm.max_iterations = std::min(lm.max_iterations, kCandidateMaxIterations);
  }
  Solution sol{setup, setup.a0, {}};
  if (ctx->loss == RobustLoss::kNone || ctx->scale_f == 0.0) {
    const QuadricProblem plain(p_P, setup.b0, setup.G, RobustLoss::kNone, 1.0, &moments);
    sol.summary = SolveLevenbergMarquardt(plain, &sol.a, lm);
    *iterations += sol.summary.iterations;
    if (ctx->loss == RobustLoss::kNone) return sol;
    if (sol.summary.termination == LmTermination::kNumericalFailure) return sol;
    ctx->scale_f = AutoScale(p_P, Full(setup, sol.a), ctx->loss);
  }
  const QuadricProblem robust(p_P, setup.b0, setup.G, ctx->loss, ctx->scale_f);
  sol.summary = SolveLevenbergMarquardt(robust, &sol.a, lm);
  *iterations += sol.summary.iterations;
  return sol;
}

// ---- Covariance of the solved parameters ----

// Cov_a = s^2 (J^T J)^-1 with s^2 = SSR / (n - p), or for a robust loss Huber's (1981, "Robust
// Statistics", Sec. 7.6) [sum psi^2 / (n - p)] / [sum psi' / n]^2 in place of s^2.
bool ParameterCovariance(const QuadricStatistics& stats, int p, RobustLoss loss, LmMatrix* cov) {
  const int n = stats.count;
  // Statistics without the information matrix (a ranked candidate's) give no covariance.
  if (n <= p || stats.information.rows() != p || stats.information.cols() != p) return false;
  double s2 = stats.sum_squared_residuals / (n - p);
  if (loss != RobustLoss::kNone) {
    const double slope = stats.sum_influence_slope / n;
    if (!(slope > 0.0)) return false;
    s2 = stats.sum_squared_influence / (n - p) / (slope * slope);
  }
  const Eigen::LLT<LmMatrix> llt(stats.information);
  if (llt.info() != Eigen::Success) return false;
  *cov = s2 * llt.solve(LmMatrix::Identity(p, p));
  return cov->allFinite();
}

// ---- Classification (FitOptions::curvature_tolerance, curvature_significance) ----

// The standard deviations (1/m) of kx, ky and kx - ky.
struct CurvatureSigma {
  double kx = 0.0;
  double ky = 0.0;
  double difference = 0.0;
};

Model Classify(const Eigen::Vector2d& k, const CurvatureSigma& sigma, const FitOptions& o) {
  const double z = o.curvature_significance;
  const auto is_zero = [&](double c, double sigma_c) {
    return std::abs(c) <= std::max(o.curvature_tolerance, z * sigma_c);
  };
  const bool x_is_small = std::abs(k.x()) <= std::abs(k.y());
  const double small = x_is_small ? k.x() : k.y();
  const double small_sigma = x_is_small ? sigma.kx : sigma.ky;
  if (is_zero(k.x(), sigma.kx) && is_zero(k.y(), sigma.ky)) return Model::kPlane;
  const bool cylindric = is_zero(small, small_sigma);
  const bool circular = is_zero(k.x() - k.y(), sigma.difference);
  if (cylindric && circular) {
    return std::abs(small) <= 0.5 * std::abs(k.x() - k.y()) ? Model::kCylindricParaboloid
                                                            : Model::kCircularParaboloid;
  }
  if (cylindric) return Model::kCylindricParaboloid;
  if (circular) return Model::kCircularParaboloid;
  return Model::kParaboloid;
}

// ---- Covariance of the returned surface ----

bool Covariance(const Solution& sol, const QuadricStatistics& stats, const Decisions& d,
                const FinalSurface& nominal, const PreparedPoints& prep, RobustLoss loss,
                Eigen::Matrix<double, 8, 8>* cov) {
  const int p = static_cast<int>(sol.a.size());
  LmMatrix cov_a(p, p);
  if (!ParameterCovariance(stats, p, loss, &cov_a)) return false;
  // M = d(tangent)/da by central differences of the (smooth) canonicalisation.
  Eigen::Matrix<double, 8, Eigen::Dynamic, Eigen::ColMajor, 8, kMaxLmParameters> M(8, p);
  for (int j = 0; j < p; ++j) {
    const double h = 1e-6 * (1.0 + std::abs(sol.a(j)));
    LmVector plus = sol.a;
    LmVector minus = sol.a;
    plus(j) += h;
    minus(j) -= h;
    const FinalSurface fp = Finalize(sol.setup.model, Full(sol.setup, plus), d, prep);
    const FinalSurface fm = Finalize(sol.setup.model, Full(sol.setup, minus), d, prep);
    M.col(j) = (Tangent(fp, nominal) - Tangent(fm, nominal)) / (2.0 * h);
  }
  *cov = M * cov_a * M.transpose();
  return cov->allFinite();
}

// ---- Candidates ----

struct Candidate {
  bool valid = false;
  Solution solution;
  Decisions decisions;
  FinalSurface surface;
  QuadricStatistics stats;
  double error_m = kNaN;  // residual standard error of the first-order distances
};

QuadricProblem MakeProblem(const Setup& setup, const PreparedPoints& prep,
                           const QuadricMoments& moments, const LossContext& ctx) {
  return QuadricProblem(prep.p_P, setup.b0, setup.G, ctx.loss,
                        ctx.loss == RobustLoss::kNone ? 1.0 : ctx.scale_f, &moments);
}

// `known` (if given) holds the statistics of `sol` already computed. A kAuto candidate only needs
// its error to be ranked (`with_information` false: its stats.information stays empty; the one
// chosen is refined, which evaluates it again in full).
Candidate Evaluate(Solution sol, const PreparedPoints& prep, const QuadricMoments& moments,
                   const FitOptions& o, const LossContext& ctx,
                   const QuadricStatistics* known = nullptr, bool with_information = true) {
  Candidate c;
  c.solution = std::move(sol);
  const Solution& s = c.solution;
  if (s.summary.termination == LmTermination::kNumericalFailure || !s.a.allFinite()) return c;
  const QuadricVector b = Full(s.setup, s.a);
  c.decisions = Decide(s.setup.model, b, prep, o);
  c.surface = Finalize(s.setup.model, b, c.decisions, prep);
  if (!IsValidSurface(c.surface)) return c;
  c.stats = known != nullptr
                ? *known
                : MakeProblem(s.setup, prep, moments, ctx).Statistics(s.a, with_information);
  const int dof = c.stats.count - static_cast<int>(s.a.size());
  c.error_m = dof > 0 ? std::sqrt(c.stats.sum_squared_distances / dof) : kNaN;
  c.valid = true;
  return c;
}

struct Fitter {
  const PreparedPoints& prep;
  const FitOptions& o;
  LossContext ctx;
  HeightField hf;
  QuadricMoments moments;
  int iterations = 0;

  Solution SolveSetup(const Setup& setup, bool candidate = false) {
    return Solve(setup, prep.p_P, moments, o, &ctx, &iterations, candidate);
  }
  Candidate Evaluated(Solution sol, const QuadricStatistics* known = nullptr,
                      bool with_information = true) {
    return Evaluate(std::move(sol), prep, moments, o, ctx, known, with_information);
  }

  Candidate Run(const Setup& setup, bool candidate = false) {
    return Evaluated(SolveSetup(setup, candidate), nullptr, !candidate);
  }

  // Continues a candidate's solve to the options' tolerances (if that fails, the candidate as it
  // was, evaluated in full).
  Candidate Refine(const Candidate& c) {
    Setup setup = c.solution.setup;
    setup.a0 = c.solution.a;
    Candidate refined = Run(setup);
    return refined.valid ? refined : Evaluated(c.solution);
  }

  // The general paraboloid, classified and refit; `general_b` receives the general solution.
  Candidate Paraboloids(QuadricVector* general_b) {
    const Setup general =
        ParaboloidSetup(o.constrain_apex, hf.k, Eigen::Vector3d(0.0, 0.0, hf.spin_rad),
                        Eigen::Vector3d(0.0, 0.0, hf.height_m));
    const Solution sol = SolveSetup(general);
    const QuadricVector b = Full(sol.setup, sol.a);
    *general_b = b;
    if (sol.summary.termination == LmTermination::kNumericalFailure || !b.allFinite()) {
      return Evaluated(sol);
    }
    const QuadricStatistics stats = MakeProblem(sol.setup, prep, moments, ctx).Statistics(sol.a);
    const int p = static_cast<int>(sol.a.size());
    LmMatrix cov(p, p);
    CurvatureSigma sigma;
    if (ParameterCovariance(stats, p, ctx.loss, &cov)) {
      sigma = {std::sqrt(cov(0, 0)), std::sqrt(cov(1, 1)),
               std::sqrt(std::max(cov(0, 0) + cov(1, 1) - 2.0 * cov(0, 1), 0.0))};
    }
    const Model model = Classify(b.head<2>(), sigma, o);
    if (model == Model::kParaboloid) return Evaluated(sol, &stats);
    Candidate refit = Run(RefitSetup(model, b, o.constrain_apex));
    if (!refit.valid && model != Model::kPlane) refit = Run(PlaneSetup());
    return refit;
  }

  // From the general paraboloid when given (a kAuto candidate), else from the height field.
  Candidate Sphere(const QuadricVector* general_b) {
    if (general_b != nullptr) {
      return Run(SphereSetup(0.5 * ((*general_b)(0) + (*general_b)(1)), general_b->tail<3>()),
                 true);
    }
    return Run(SphereSetup(0.5 * (hf.k(0) + hf.k(1)), Eigen::Vector3d(0.0, 0.0, hf.height_m)));
  }

  Candidate Cylinder(const QuadricVector* general_b) {
    if (general_b != nullptr) {
      Eigen::Vector2d k;
      Eigen::Matrix3d R;
      SmallCurvatureAlongX(*general_b, &k, &R);
      return Run(CylinderSetup(k.y(), Log(R), (*general_b)(8)), true);
    }
    return Run(CylinderSetup(hf.k(1), Eigen::Vector3d(0.0, 0.0, hf.spin_rad), hf.height_m));
  }
};

// A non-paraboloid must also beat the paraboloid by this much (m), so that a noise-free plane or
// paraboloid (errors at rounding level) stays one.
constexpr double kExactFitMargin_m = 1e-9;

int MinimumPoints(const FitOptions& o) {
  switch (o.surface) {
    case SurfaceChoice::kPlane:
      return NumParameters(Model::kPlane, true) + 1;
    case SurfaceChoice::kSphere:
      return NumParameters(Model::kSphere, true) + 1;
    case SurfaceChoice::kCylinder:
      return NumParameters(Model::kCylinder, true) + 1;
    case SurfaceChoice::kAuto:
    case SurfaceChoice::kParaboloid:
      return NumParameters(Model::kParaboloid, o.constrain_apex) + 1;
  }
  return 0;
}

}  // namespace

std::string_view ToString(FitStatus status) {
  switch (status) {
    case FitStatus::kConverged:
      return "converged";
    case FitStatus::kMaxIterations:
      return "max_iterations";
    case FitStatus::kTooFewPoints:
      return "too_few_points";
    case FitStatus::kCoincidentPoints:
      return "coincident_points";
    case FitStatus::kCollinearPoints:
      return "collinear_points";
    case FitStatus::kNonFinitePoints:
      return "non_finite_points";
    case FitStatus::kNumericalFailure:
      return "numerical_failure";
  }
  return "unknown";
}

SurfaceFit FitSurface(std::span<const Eigen::Vector3d> points_W, const FitOptions& options) {
  options.Validate();
  SurfaceFit fit;
  fit.paraboloid_error_m = fit.sphere_error_m = fit.cylinder_error_m = kNaN;
  const PreparedPoints prep = internal::PreparePoints(points_W, options, MinimumPoints(options));
  fit.num_dropped = prep.num_dropped;
  fit.num_points = static_cast<int>(prep.p_P.size());
  if (prep.status != FitStatus::kConverged) {
    fit.status = prep.status;
    return fit;
  }

  const QuadricMoments moments(prep.p_P);
  Fitter fitter{prep,
                options,
                {options.robust_loss, 2.0 * options.robust_scale_m},
                internal::FitHeightField(moments),
                moments};
  Candidate chosen;
  QuadricVector general_b;
  switch (options.surface) {
    case SurfaceChoice::kPlane:
      chosen = fitter.Run(PlaneSetup());
      break;
    case SurfaceChoice::kSphere:
      chosen = fitter.Sphere(nullptr);
      fit.sphere_error_m = chosen.error_m;
      break;
    case SurfaceChoice::kCylinder:
      chosen = fitter.Cylinder(nullptr);
      fit.cylinder_error_m = chosen.error_m;
      break;
    case SurfaceChoice::kParaboloid:
      chosen = fitter.Paraboloids(&general_b);
      fit.paraboloid_error_m = chosen.error_m;
      break;
    case SurfaceChoice::kAuto: {
      chosen = fitter.Paraboloids(&general_b);
      const bool general_ok = general_b.allFinite();
      const Candidate sphere = fitter.Sphere(general_ok ? &general_b : nullptr);
      const Candidate cylinder = fitter.Cylinder(general_ok ? &general_b : nullptr);
      fit.paraboloid_error_m = chosen.error_m;
      fit.sphere_error_m = sphere.error_m;
      fit.cylinder_error_m = cylinder.error_m;
      // A non-paraboloid only when clearly better (FitOptions::non_paraboloid_factor).
      const double bar = chosen.valid ? options.non_paraboloid_factor * chosen.error_m
                                      : std::numeric_limits<double>::infinity();
      const bool sphere_ok = sphere.valid && sphere.error_m < bar - kExactFitMargin_m;
      const bool cylinder_ok = cylinder.valid && cylinder.error_m < bar - kExactFitMargin_m;
      if (sphere_ok && (!cylinder_ok || sphere.error_m <= cylinder.error_m)) {
        chosen = fitter.Refine(sphere);
      } else if (cylinder_ok) {
        chosen = fitter.Refine(cylinder);
      }
      break;
    }
  }
  fit.iterations = fitter.iterations;
  fit.robust_scale_m = options.robust_loss == RobustLoss::kNone ? 0.0 : 0.5 * fitter.ctx.scale_f;
  fit.last_solve = chosen.solution.summary;
  if (!chosen.valid) {
    fit.status = FitStatus::kNumericalFailure;
    return fit;
  }
  fit.status = chosen.solution.summary.termination == LmTermination::kMaxIterations
                   ? FitStatus::kMaxIterations
                   : FitStatus::kConverged;
  fit.surface = chosen.surface.surface;
  fit.k = chosen.surface.k;
  fit.X_WL = Pose::FromRotation(chosen.surface.R_WL, chosen.surface.c_W);
  fit.final_cost = chosen.solution.summary.final_cost;
  fit.rms_distance_m = std::sqrt(chosen.stats.sum_squared_distances / chosen.stats.count);
  fit.has_covariance = Covariance(chosen.solution, chosen.stats, chosen.decisions, chosen.surface,
                                  prep, options.robust_loss, &fit.covariance);
  if (!fit.has_covariance) fit.covariance.setZero();
  return fit;
}

}  // namespace foothold

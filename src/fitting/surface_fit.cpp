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

namespace foothold {
namespace {

using internal::HeightField;
using internal::PreparedPoints;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The models the fit solves, each an affine parametrization b = b0 + G a of quadric_model.h in
// the plane frame P (its origin the centroid, z the plane normal).
enum class Model {
  kParaboloid,           // (kx, ky, r, c) or, constrained, (kx, ky, r, t): c = t z
  kCylindricParaboloid,  // (ky, r, c across the axis) or (ky, r, t); kx = 0
  kCircularParaboloid,   // (k, rx, ry, c) or (k, rx, ry, t); kx = ky = k, no spin
  kPlane,                // (rx, ry, t)
  kSphere,               // (k, c) with K = (k, k, k) and r = 0: the model normal is P's z
  kCylinder,             // (k, r, t) with K = (0, k, k)
};

struct Setup {
  Model model = Model::kPlane;
  QuadricVector b0 = QuadricVector::Zero();
  QuadricMap G;
  LmVector a0;
};

// Rotation by pi/2 about z: post-multiplying a frame by it makes the old y axis the new x axis.
Eigen::Matrix3d QuarterTurn() {
  Eigen::Matrix3d W;
  W << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return W;
}

// The rotation vector (z component 0) of the minimal rotation taking z onto the unit vector n.
Eigen::Vector3d MinimalRotationVector(const Eigen::Vector3d& n) {
  const Eigen::Vector3d axis(-n.y(), n.x(), 0.0);  // z x n
  const double s = axis.norm();
  const double angle = std::atan2(s, n.z());
  if (s < 1e-300) return n.z() > 0.0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(M_PI, 0, 0);
  return axis * (angle / s);
}

int NumParameters(Model model, bool constrain_apex) {
  switch (model) {
    case Model::kParaboloid:
      return constrain_apex ? 6 : 8;
    case Model::kCylindricParaboloid:
      return constrain_apex ? 5 : 6;
    case Model::kCircularParaboloid:
      return constrain_apex ? 4 : 6;
    case Model::kPlane:
      return 3;
    case Model::kSphere:
      return 4;
    case Model::kCylinder:
      return 5;
  }
  return 0;
}

Setup MakeSetup(Model model, bool constrain_apex) {
  Setup s;
  s.model = model;
  const int p = NumParameters(model, constrain_apex);
  s.G = QuadricMap::Zero(9, p);
  s.a0 = LmVector::Zero(p);
  return s;
}

// Maps parameters [first, first + 3) to the rotation vector.
void MapRotation(Setup* s, int first) {
  for (int i = 0; i < 3; ++i) s->G(3 + i, first + i) = 1.0;
}

Setup ParaboloidSetup(bool constrain_apex, const Eigen::Vector2d& k, const Eigen::Vector3d& r,
                      const Eigen::Vector3d& c) {
  Setup s = MakeSetup(Model::kParaboloid, constrain_apex);
  s.G(0, 0) = 1.0;
  s.G(1, 1) = 1.0;
  MapRotation(&s, 2);
  s.a0.head<2>() = k;
  s.a0.segment<3>(2) = r;
  if (constrain_apex) {
    s.G(8, 5) = 1.0;
    s.a0(5) = c.z();
  } else {
    for (int i = 0; i < 3; ++i) s.G(6 + i, 5 + i) = 1.0;
    s.a0.tail<3>() = c;
  }
  return s;
}

// The zero curvature along local x: K = (0, ky, 0).
Setup CylindricSetup(bool constrain_apex, double ky, const Eigen::Vector3d& r,
                     const Eigen::Vector3d& c) {
  Setup s = MakeSetup(Model::kCylindricParaboloid, constrain_apex);
  s.G(1, 0) = 1.0;
  MapRotation(&s, 1);
  s.a0(0) = ky;
  s.a0.segment<3>(1) = r;
  if (constrain_apex) {
    s.G(8, 4) = 1.0;
    s.a0(4) = c.z();
  } else {
    // Translation along the axis is a gauge: the apex moves only across the starting axis.
    const Eigen::Matrix3d R = Exp(r);
    s.b0.tail<3>() = c;
    s.G.block<3, 1>(6, 4) = R.col(1);
    s.G.block<3, 1>(6, 5) = R.col(2);
  }
  return s;
}

Setup CircularSetup(bool constrain_apex, double k, const Eigen::Vector3d& normal,
                    const Eigen::Vector3d& c) {
  Setup s = MakeSetup(Model::kCircularParaboloid, constrain_apex);
  s.G(0, 0) = 1.0;
  s.G(1, 0) = 1.0;
  s.G(3, 1) = 1.0;
  s.G(4, 2) = 1.0;
  const Eigen::Vector3d r = MinimalRotationVector(normal);
  s.a0(0) = k;
  s.a0(1) = r.x();
  s.a0(2) = r.y();
  if (constrain_apex) {
    s.G(8, 3) = 1.0;
    s.a0(3) = c.z();
  } else {
    for (int i = 0; i < 3; ++i) s.G(6 + i, 3 + i) = 1.0;
    s.a0.tail<3>() = c;
  }
  return s;
}

// Starts at the linear least-squares plane (a = 0), the plain optimum.
Setup PlaneSetup() {
  Setup s = MakeSetup(Model::kPlane, true);
  s.G(3, 0) = 1.0;
  s.G(4, 1) = 1.0;
  s.G(8, 2) = 1.0;
  return s;
}

Setup SphereSetup(double k, const Eigen::Vector3d& c) {
  Setup s = MakeSetup(Model::kSphere, true);
  s.G(0, 0) = s.G(1, 0) = s.G(2, 0) = 1.0;
  for (int i = 0; i < 3; ++i) s.G(6 + i, 1 + i) = 1.0;
  s.a0(0) = k;
  s.a0.tail<3>() = c;
  return s;
}

Setup CylinderSetup(double k, const Eigen::Vector3d& r, double t) {
  Setup s = MakeSetup(Model::kCylinder, true);
  s.G(1, 0) = s.G(2, 0) = 1.0;
  MapRotation(&s, 1);
  s.G(8, 4) = 1.0;
  s.a0(0) = k;
  s.a0.segment<3>(1) = r;
  s.a0(4) = t;
  return s;
}

QuadricVector Full(const Setup& s, const LmVector& a) { return s.b0 + s.G * a; }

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
  if (n <= p) return false;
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

// The frame of the general paraboloid b with local x along its curvature of smaller magnitude.
void SmallCurvatureAlongX(const QuadricVector& b, Eigen::Vector2d* k, Eigen::Matrix3d* R) {
  *k = b.head<2>();
  *R = Exp(b.segment<3>(3));
  if (std::abs(k->x()) > std::abs(k->y())) {
    *R = *R * QuarterTurn();
    std::swap(k->x(), k->y());
  }
}

Setup RefitSetup(Model model, const QuadricVector& b, bool constrain_apex) {
  Eigen::Vector2d k;
  Eigen::Matrix3d R;
  SmallCurvatureAlongX(b, &k, &R);
  const Eigen::Vector3d c = b.tail<3>();
  switch (model) {
    case Model::kCylindricParaboloid:
      return CylindricSetup(constrain_apex, k.y(), Log(R), c);
    case Model::kCircularParaboloid:
      return CircularSetup(constrain_apex, 0.5 * (k.x() + k.y()), R.col(2), c);
    default:
      return PlaneSetup();
  }
}

// ---- The returned surface ----

struct Decisions {
  bool flip = false;       // rotate by pi about local x and negate k (a symmetry of f = 0)
  bool swap = false;       // post-multiply by QuarterTurn() and swap kx, ky
  bool half_turn = false;  // post-multiply by Rz(pi)
};

struct FinalSurface {
  SurfaceType surface = SurfaceType::kPlane;
  Eigen::Vector2d k = Eigen::Vector2d::Zero();
  Eigen::Matrix3d R_WL = Eigen::Matrix3d::Identity();
  Eigen::Vector3d c_W = Eigen::Vector3d::Zero();
};

Eigen::Matrix3d MinimalRotation(const Eigen::Vector3d& n) {
  return Exp(MinimalRotationVector(n.normalized()));
}

bool HasSpin(Model m) {
  return m == Model::kParaboloid || m == Model::kCylindricParaboloid || m == Model::kCylinder;
}

// The frame before the canonical decisions: in the world, with the sphere re-anchored.
void RawFrame(Model model, const QuadricVector& b, const PreparedPoints& prep, Eigen::Vector3d* K,
              Eigen::Matrix3d* R_WL, Eigen::Vector3d* c_W) {
  *K = b.head<3>();
  Eigen::Matrix3d R_PL = Exp(b.segment<3>(3));
  Eigen::Vector3d c_P = b.tail<3>();
  if (model == Model::kSphere) {
    // The sphere point nearest the centroid (P's origin) and the direction from the centre
    // o = c + z/k through it, in a form without cancellation as k -> 0:
    // u = (k c + z)/|k c + z|, apex = u (k |c|^2 + 2 c_z) / (|k c + z| + 1).
    const double k = b(0);
    const Eigen::Vector3d v = k * c_P + Eigen::Vector3d::UnitZ();
    const double nv = v.norm();
    if (nv > 1e-12) {
      const Eigen::Vector3d u = v / nv;
      c_P = u * ((k * c_P.squaredNorm() + 2.0 * c_P.z()) / (nv + 1.0));
      R_PL = MinimalRotation(u);
    }
  }
  *R_WL = prep.R_WP * R_PL;
  *c_W = prep.m_W + prep.R_WP * c_P;
}

FinalSurface Finalize(Model model, const QuadricVector& b, const Decisions& d,
                      const PreparedPoints& prep) {
  Eigen::Vector3d K;
  FinalSurface out;
  RawFrame(model, b, prep, &K, &out.R_WL, &out.c_W);
  if (d.flip) {
    out.R_WL = out.R_WL * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
    K = -K;
  }
  if (d.swap) {
    out.R_WL = out.R_WL * QuarterTurn();
    std::swap(K(0), K(1));
  }
  if (HasSpin(model)) {
    if (d.half_turn) out.R_WL = out.R_WL * Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal();
  } else {
    out.R_WL = MinimalRotation(out.R_WL.col(2));
  }
  switch (model) {
    case Model::kParaboloid:
      out.surface =
          K(0) * K(1) < 0.0 ? SurfaceType::kHyperbolicParaboloid : SurfaceType::kEllipticParaboloid;
      out.k = K.head<2>();
      break;
    case Model::kCylindricParaboloid:
      out.surface = SurfaceType::kCylindricParaboloid;
      out.k = Eigen::Vector2d(0.0, K(1));
      break;
    case Model::kCircularParaboloid:
      out.surface = SurfaceType::kCircularParaboloid;
      out.k = Eigen::Vector2d(K(0), K(0));
      break;
    case Model::kPlane:
      out.surface = SurfaceType::kPlane;
      out.k = Eigen::Vector2d::Zero();
      break;
    case Model::kSphere:
      out.surface = SurfaceType::kSphere;
      out.k = Eigen::Vector2d(K(0), K(0));
      break;
    case Model::kCylinder:
      out.surface = SurfaceType::kCylinder;
      out.k = Eigen::Vector2d(0.0, K(1));
      break;
  }
  return out;
}

double RotationAngle(const Eigen::Matrix3d& R) { return Log(R).norm(); }

Decisions Decide(Model model, const QuadricVector& b, const PreparedPoints& prep,
                 const FitOptions& o) {
  Decisions d;
  Eigen::Vector3d K;
  Eigen::Matrix3d R;
  Eigen::Vector3d c;
  RawFrame(model, b, prep, &K, &R, &c);
  d.flip = R.col(2).dot(o.viewpoint_W - c) < 0.0;
  if (d.flip) R = R * Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal();
  d.swap = model == Model::kParaboloid && std::abs(K(0)) > std::abs(K(1));
  if (d.swap) R = R * QuarterTurn();
  if (HasSpin(model)) {
    d.half_turn =
        RotationAngle(R * Eigen::Vector3d(-1.0, -1.0, 1.0).asDiagonal()) < RotationAngle(R);
  }
  return d;
}

// Whether the surface is one Patch accepts (a curvature that the constraints drove to zero is
// not).
bool IsValidSurface(const FinalSurface& s) {
  if (!s.k.allFinite() || !s.R_WL.allFinite() || !s.c_W.allFinite()) return false;
  switch (s.surface) {
    case SurfaceType::kPlane:
      return true;
    case SurfaceType::kEllipticParaboloid:
      return s.k.x() * s.k.y() > 0.0 && s.k.x() != s.k.y();
    case SurfaceType::kHyperbolicParaboloid:
      return s.k.x() * s.k.y() < 0.0;
    default:
      return s.k.y() != 0.0;
  }
}

// ---- Covariance ----

// (dk, dtheta, dc_L) of `s` relative to `nominal`.
Eigen::Matrix<double, 8, 1> Tangent(const FinalSurface& s, const FinalSurface& nominal) {
  Eigen::Matrix<double, 8, 1> t;
  t.head<2>() = s.k - nominal.k;
  t.segment<3>(2) = Log(nominal.R_WL.transpose() * s.R_WL);
  t.tail<3>() = nominal.R_WL.transpose() * (s.c_W - nominal.c_W);
  return t;
}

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

Candidate Evaluate(Solution sol, const PreparedPoints& prep, const QuadricMoments& moments,
                   const FitOptions& o, const LossContext& ctx) {
  Candidate c;
  c.solution = std::move(sol);
  const Solution& s = c.solution;
  if (s.summary.termination == LmTermination::kNumericalFailure || !s.a.allFinite()) return c;
  const QuadricVector b = Full(s.setup, s.a);
  c.decisions = Decide(s.setup.model, b, prep, o);
  c.surface = Finalize(s.setup.model, b, c.decisions, prep);
  if (!IsValidSurface(c.surface)) return c;
  c.stats = MakeProblem(s.setup, prep, moments, ctx).Statistics(s.a);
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
  Candidate Evaluated(Solution sol) { return Evaluate(std::move(sol), prep, moments, o, ctx); }

  Candidate Run(const Setup& setup, bool candidate = false) {
    return Evaluated(SolveSetup(setup, candidate));
  }

  // Continues a candidate's solve to the options' tolerances.
  Candidate Refine(const Candidate& c) {
    Setup setup = c.solution.setup;
    setup.a0 = c.solution.a;
    Candidate refined = Run(setup);
    return refined.valid ? refined : c;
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
    if (model == Model::kParaboloid) return Evaluated(sol);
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

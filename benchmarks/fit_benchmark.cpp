// Fitting speed at 50, 500 and 5000 points: FitSurface per surface choice, FitPatch, and the
// paraboloid's least-squares problem solved by foothold's Levenberg-Marquardt (moment and
// per-point evaluation) and, when Ceres is found, by Ceres with the same residuals, Jacobian,
// start and tolerances.
//
//   ./build/benchmarks/fit_benchmark --benchmark_repetitions=5 --benchmark_min_time=0.05
//       --benchmark_report_aggregates_only=true [--benchmark_filter=...]   (one command line)
//
// Results, the machine and the ratios against the peers: benchmarks/README.md.
#include <cmath>
#include <random>
#include <span>
#include <vector>

#include <benchmark/benchmark.h>
#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "foothold/fitting/patch_fit.h"
#include "foothold/fitting/quadric_model.h"
#include "foothold/fitting/surface_fit.h"
#include "foothold/geometry/so3.h"
#include "foothold/patch/sampling.h"

#ifdef FOOTHOLD_HAVE_CERES
#include <ceres/ceres.h>
#endif
#ifdef FOOTHOLD_HAVE_PCL
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/surface/mls.h>
#endif

namespace foothold {
namespace {

// An elliptic paraboloid (k = (2, 5) 1/m, 10 x 8 cm) at 1.2 m with 1 mm + 1 mm/m^2 depth noise
// along the rays from the origin.
std::vector<Eigen::Vector3d> Neighborhood(int n) {
  std::mt19937_64 rng(7);
  const Eigen::Matrix3d R = Exp(Eigen::Vector3d(2.9, 0.3, 0.1));  // facing the origin, tilted
  const Patch patch(SurfaceType::kEllipticParaboloid, {2.0, 5.0}, Boundary::Ellipse(0.1, 0.08),
                    Pose::FromRotation(R, Eigen::Vector3d(0.1, -0.2, 1.2)));
  std::normal_distribution<double> gauss(0.0, 1.0);
  std::vector<Eigen::Vector3d> points = SampleUniform(patch, n, rng);
  for (Eigen::Vector3d& p : points) {
    const double range = p.norm();
    p *= 1.0 + (0.001 + 0.001 * range * range) * gauss(rng) / range;
  }
  return points;
}

void BM_FitSurface(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> points = Neighborhood(static_cast<int>(state.range(1)));
  FitOptions options;
  options.surface = static_cast<SurfaceChoice>(state.range(0));
  int iterations = 0;
  for (auto _ : state) {
    const SurfaceFit fit = FitSurface(points, options);
    benchmark::DoNotOptimize(fit.k);
    iterations = fit.iterations;
  }
  state.SetLabel(std::string(ToString(options.surface)));
  state.counters["lm_steps"] = iterations;
}
BENCHMARK(BM_FitSurface)
    ->ArgsProduct({{static_cast<int>(SurfaceChoice::kParaboloid),
                    static_cast<int>(SurfaceChoice::kAuto), static_cast<int>(SurfaceChoice::kPlane),
                    static_cast<int>(SurfaceChoice::kSphere),
                    static_cast<int>(SurfaceChoice::kCylinder)},
                   {50, 500, 5000}})
    ->Unit(benchmark::kMicrosecond);

// The whole patch: surface, boundary, exact residual and coverage (the default validation).
void BM_FitPatch(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> points = Neighborhood(static_cast<int>(state.range(1)));
  FitOptions options;
  options.surface = static_cast<SurfaceChoice>(state.range(0));
  options.min_points = 1;
  PatchRejection rejection = PatchRejection::kNone;
  for (auto _ : state) {
    const PatchFit fit = FitPatch(points, options);
    benchmark::DoNotOptimize(fit.coverage);
    rejection = fit.rejection;
  }
  state.SetLabel(std::string(ToString(options.surface)) + " " + std::string(ToString(rejection)));
}
BENCHMARK(BM_FitPatch)
    ->ArgsProduct({{static_cast<int>(SurfaceChoice::kParaboloid),
                    static_cast<int>(SurfaceChoice::kAuto)},
                   {50, 500, 5000}})
    ->Unit(benchmark::kMicrosecond);

// The paraboloid problem FitSurface solves by default: points in the plane-fit frame (centroid,
// normal), parameters a = (kx, ky, r, t) with the apex c = t z (constrain_apex), started at the
// plane a = 0.
struct ParaboloidProblem {
  std::vector<Eigen::Vector3d> points_P;
  QuadricMap G = QuadricMap::Zero(9, 6);

  explicit ParaboloidProblem(int n) {
    const std::vector<Eigen::Vector3d> points = Neighborhood(n);
    Eigen::Vector3d m = Eigen::Vector3d::Zero();
    for (const Eigen::Vector3d& p : points) m += p;
    m /= n;
    Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
    for (const Eigen::Vector3d& p : points) S += (p - m) * (p - m).transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen(S);
    // Eigenvalues ascending: the normal is the first eigenvector (toward the sensor), x the last.
    Eigen::Matrix3d R;
    R.col(2) = eigen.eigenvectors().col(0);
    if (R.col(2).dot(-m) < 0) R.col(2) = -R.col(2);
    R.col(0) = eigen.eigenvectors().col(2);
    R.col(1) = R.col(2).cross(R.col(0));
    for (const Eigen::Vector3d& p : points) points_P.push_back(R.transpose() * (p - m));
    G(0, 0) = G(1, 1) = G(3, 2) = G(4, 3) = G(5, 4) = G(8, 5) = 1.0;
  }
};

void BM_Foothold_ParaboloidSolve(benchmark::State& state) {
  const ParaboloidProblem problem(static_cast<int>(state.range(0)));
  const auto evaluation = static_cast<QuadricEvaluation>(state.range(1));
  LmSummary summary;
  for (auto _ : state) {
    const QuadricProblem p(problem.points_P, QuadricVector::Zero(), problem.G, RobustLoss::kNone,
                           1.0, nullptr, evaluation);
    LmVector a = LmVector::Zero(6);
    summary = SolveLevenbergMarquardt(p, &a, LmOptions{});
    benchmark::DoNotOptimize(a);
  }
  state.SetLabel(evaluation == QuadricEvaluation::kAuto ? "moments" : "per point");
  state.counters["lm_steps"] = summary.iterations;
  state.counters["final_cost"] = summary.final_cost;
}
BENCHMARK(BM_Foothold_ParaboloidSolve)
    ->ArgsProduct({{50, 500, 5000},
                   {static_cast<int>(QuadricEvaluation::kAuto),
                    static_cast<int>(QuadricEvaluation::kPerPoint)}})
    ->Unit(benchmark::kMicrosecond);

#ifdef FOOTHOLD_HAVE_CERES
// All n residuals in one block with the analytic Jacobian of quadric_model.h (Exp and its
// derivative once per evaluation, as foothold does), so Ceres pays no per-block overhead.
class ParaboloidCost final : public ceres::CostFunction {
 public:
  explicit ParaboloidCost(const ParaboloidProblem& problem) : problem_(problem) {
    set_num_residuals(static_cast<int>(problem.points_P.size()));
    mutable_parameter_block_sizes()->push_back(6);
  }

  bool Evaluate(double const* const* parameters, double* residuals,
                double** jacobians) const override {
    const Eigen::Map<const Eigen::Matrix<double, 6, 1>> a(parameters[0]);
    const double kx = a(0);
    const double ky = a(1);
    const Eigen::Vector3d r = a.segment<3>(2);
    const Eigen::Vector3d c(0.0, 0.0, a(5));
    const Eigen::Matrix3d R = Exp(r);
    const std::array<Eigen::Matrix3d, 3> dR = ExpDerivative(r);
    const std::size_t n = problem_.points_P.size();
    for (std::size_t i = 0; i < n; ++i) {
      const Eigen::Vector3d d = problem_.points_P[i] - c;
      const Eigen::Vector3d q = R.transpose() * d;
      residuals[i] = kx * q.x() * q.x() + ky * q.y() * q.y() - 2.0 * q.z();
      if (jacobians != nullptr && jacobians[0] != nullptr) {
        const Eigen::Vector3d g(2.0 * kx * q.x(), 2.0 * ky * q.y(), -2.0);
        double* row = jacobians[0] + 6 * i;
        row[0] = q.x() * q.x();
        row[1] = q.y() * q.y();
        for (int j = 0; j < 3; ++j)
          row[2 + j] = g.dot(dR[static_cast<std::size_t>(j)].transpose() * d);
        row[5] = -(R * g).z();
      }
    }
    return true;
  }

 private:
  const ParaboloidProblem& problem_;
};

void BM_Ceres_ParaboloidSolve(benchmark::State& state) {
  const ParaboloidProblem problem(static_cast<int>(state.range(0)));
  ParaboloidCost cost(problem);
  ceres::Solver::Options options;
  options.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  options.linear_solver_type = static_cast<ceres::LinearSolverType>(state.range(1));
  options.max_num_iterations = 100;
  options.function_tolerance = 1e-6;
  options.parameter_tolerance = 1e-8;
  options.gradient_tolerance = 1e-10;
  options.logging_type = ceres::SILENT;
  options.num_threads = 1;
  ceres::Problem::Options problem_options;
  problem_options.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  ceres::Solver::Summary summary;
  for (auto _ : state) {
    double a[6] = {0, 0, 0, 0, 0, 0};
    ceres::Problem p(problem_options);
    p.AddResidualBlock(&cost, nullptr, a);
    ceres::Solve(options, &p, &summary);
    benchmark::DoNotOptimize(a);
  }
  state.SetLabel(options.linear_solver_type == ceres::DENSE_QR ? "DENSE_QR"
                                                               : "DENSE_NORMAL_CHOLESKY");
  state.counters["lm_steps"] = static_cast<double>(summary.iterations.size());
  state.counters["final_cost"] = summary.final_cost;
}
BENCHMARK(BM_Ceres_ParaboloidSolve)
    ->ArgsProduct({{50, 500, 5000},
                   {static_cast<int>(ceres::DENSE_NORMAL_CHOLESKY),
                    static_cast<int>(ceres::DENSE_QR)}})
    ->Unit(benchmark::kMicrosecond);
#endif

#ifdef FOOTHOLD_HAVE_PCL
// PCL's moving least squares with a second-order polynomial: the closest peer to one patch fit
// (a PCA plane, then a weighted least-squares height field z = c0 + c1 v + c2 v^2 + c3 u +
// c4 u v + c5 u^2 over it). One local surface over the whole neighborhood, about the point
// nearest its centroid, with PCL's default Gaussian weight exp(-d^2 / r^2) and r the radius
// that holds every point.
pcl::PointCloud<pcl::PointXYZ> ToPcl(const std::vector<Eigen::Vector3d>& points) {
  pcl::PointCloud<pcl::PointXYZ> cloud;
  for (const Eigen::Vector3d& p : points) {
    cloud.push_back(pcl::PointXYZ(static_cast<float>(p.x()), static_cast<float>(p.y()),
                                  static_cast<float>(p.z())));
  }
  return cloud;
}

void BM_PclMls_OneSurface(benchmark::State& state) {
  const std::vector<Eigen::Vector3d> points = Neighborhood(static_cast<int>(state.range(0)));
  const pcl::PointCloud<pcl::PointXYZ> cloud = ToPcl(points);
  Eigen::Vector3d centroid = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) centroid += p;
  centroid /= static_cast<double>(points.size());
  pcl::index_t centre = 0;
  double radius = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if ((points[i] - centroid).norm() < (points[centre] - centroid).norm()) {
      centre = static_cast<pcl::index_t>(i);
    }
  }
  for (const Eigen::Vector3d& p : points) radius = std::max(radius, (p - points[centre]).norm());
  pcl::Indices all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<pcl::index_t>(i);
  for (auto _ : state) {
    pcl::MLSResult result;
    result.computeMLSSurface(cloud, centre, all, radius, 2);
    benchmark::DoNotOptimize(result.c_vec.data());
  }
  state.SetLabel("order 2");
}
BENCHMARK(BM_PclMls_OneSurface)->Arg(50)->Arg(500)->Arg(5000)->Unit(benchmark::kMicrosecond);

// The whole MovingLeastSquares filter over the neighborhood (one local fit per point, as a
// smoothing pass runs it), for scale: it fits n surfaces where foothold fits one.
void BM_PclMls_Process(benchmark::State& state) {
  const pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(
      new pcl::PointCloud<pcl::PointXYZ>(ToPcl(Neighborhood(static_cast<int>(state.range(0))))));
  for (auto _ : state) {
    pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointNormal> mls;
    mls.setInputCloud(cloud);
    mls.setPolynomialOrder(2);
    mls.setSearchRadius(0.04);
    mls.setComputeNormals(true);
    pcl::PointCloud<pcl::PointNormal> out;
    mls.process(out);
    benchmark::DoNotOptimize(out.size());
  }
  state.SetLabel("order 2, r = 4 cm, per point");
}
BENCHMARK(BM_PclMls_Process)->Arg(50)->Arg(500)->Unit(benchmark::kMicrosecond);
#endif

}  // namespace
}  // namespace foothold

BENCHMARK_MAIN();

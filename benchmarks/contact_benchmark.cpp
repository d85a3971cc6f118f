// Contact analysis per patch, flat foot 0.20 x 0.10 m, for each surface type:
//  - BM_Analyze:    AnalyzeContact = containment + yaw intervals + one contact (goal <= 1.5 us);
//  - BM_Contact:    the same without the yaw intervals (containment at one yaw, the contact,
//                   its pose and support polygon): the 3D part alone;
//  - BM_Localize:   Foot::Localize alone (lift, contact points and type);
//  - BM_SlsqpHyperbolic: the paper's way for the hyperbolic paraboloid (Sec. IV-C, Eqs. 7-9):
//                   NLopt's SLSQP maximising zl subject to the ellipse and the foot rectangle,
//                   from the paper's start (the highest point of the ellipse, on the x axis),
//                   with its evaluations, its error against the exact enumeration, and its
//                   time relative to the exact one.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <vector>

#include "foothold/contact/contact_analysis.h"
#include "foothold/contact/rectangular_foot.h"

#ifdef FOOTHOLD_HAVE_NLOPT
#include <nlopt.hpp>
#endif

namespace foothold {
namespace {

const Pose kPose(Eigen::Vector3d(0.2, -0.3, 0.1), Eigen::Vector3d(0.5, 0.2, -0.8));

// A patch slightly bigger than the foot (paper Sec. III-B), of each type.
Patch MakePatch(SurfaceType s) {
  switch (s) {
    case SurfaceType::kPlane:
      return Patch(s, {0, 0}, Boundary::Circle(0.12), kPose);
    case SurfaceType::kEllipticParaboloid:
      return Patch(s, {-4, -7}, Boundary::Ellipse(0.13, 0.11), kPose);
    case SurfaceType::kHyperbolicParaboloid:
      return Patch(s, {5, -6}, Boundary::Ellipse(0.13, 0.11), kPose);
    case SurfaceType::kCylindricParaboloid:
      return Patch(s, {0, -6}, Boundary::Rectangle(0.12, 0.1), kPose);
    case SurfaceType::kCircularParaboloid:
      return Patch(s, {5, 5}, Boundary::Circle(0.12), kPose);
    case SurfaceType::kSphere:
      return Patch(s, {-5, -5}, Boundary::Circle(0.12), kPose);
    case SurfaceType::kCylinder:
      return Patch(s, {0, 6}, Boundary::Rectangle(0.12, 0.1), kPose);
  }
  return Patch(SurfaceType::kPlane, {0, 0}, Boundary::Circle(0.12), kPose);
}

constexpr auto& kSurfaces = kAllSurfaceTypes;

const RectangularFoot kFoot(0.20, 0.10);

// Yaws at which the foot fits, spread over the circle.
std::vector<double> ValidYaws(const Patch& patch) {
  std::vector<double> out;
  for (int i = 0; i < 720 && out.size() < 64; ++i) {
    const double yaw = 2.0 * M_PI * ((i * 37) % 720) / 720.0;
    if (kFoot.Contained(patch.boundary(), yaw, Eigen::Vector2d::Zero())) out.push_back(yaw);
  }
  return out;
}

void BM_Analyze(benchmark::State& state) {
  const Patch patch = MakePatch(kSurfaces[state.range(0)]);
  ContactQuery q;
  q.heading_W = Eigen::Vector3d(1, 0.3, 0);
  for (auto _ : state) benchmark::DoNotOptimize(AnalyzeContact(patch, kFoot, q));
  state.SetLabel(std::string(ToString(patch.surface())));
}

void BM_Contact(benchmark::State& state) {
  const Patch patch = MakePatch(kSurfaces[state.range(0)]);
  const std::vector<double> yaws = ValidYaws(patch);
  std::size_t i = 0;
  for (auto _ : state) {
    const double yaw = yaws[i++ % yaws.size()];
    const bool inside = kFoot.Contained(patch.boundary(), yaw, Eigen::Vector2d::Zero());
    const ContactSet set = kFoot.Localize(patch, yaw, Eigen::Vector2d::Zero(), 1e-9);
    const Pose X_WS = ContactPose(patch, yaw, Eigen::Vector2d::Zero(), set.delta_m);
    std::vector<Eigen::Vector2d> points_S;
    for (const Eigen::Vector3d& p : set.AllPoints()) {
      const Eigen::Vector2d d = p.head<2>();
      points_S.emplace_back(std::cos(yaw) * d.x() + std::sin(yaw) * d.y(),
                            -std::sin(yaw) * d.x() + std::cos(yaw) * d.y());
    }
    const SupportPolygon support = ComputeSupportPolygon(points_S);
    benchmark::DoNotOptimize(inside);
    benchmark::DoNotOptimize(X_WS);
    benchmark::DoNotOptimize(support);
  }
  state.SetLabel(std::string(ToString(patch.surface())));
}

void BM_Localize(benchmark::State& state) {
  const Patch patch = MakePatch(kSurfaces[state.range(0)]);
  const std::vector<double> yaws = ValidYaws(patch);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        kFoot.Localize(patch, yaws[i++ % yaws.size()], Eigen::Vector2d::Zero(), 1e-9));
  }
  state.SetLabel(std::string(ToString(patch.surface())));
}

BENCHMARK(BM_Analyze)->DenseRange(0, 6);
BENCHMARK(BM_Contact)->DenseRange(0, 6);
BENCHMARK(BM_Localize)->DenseRange(0, 6);

#ifdef FOOTHOLD_HAVE_NLOPT

struct SqpProblem {
  double kx, ky, dx, dy;
  Eigen::Vector2d corners[4];  // the foot rectangle, counter-clockwise
  int evaluations = 0;
};

double Objective(unsigned n, const double* x, double* grad, void* data) {
  (void)n;
  auto* p = static_cast<SqpProblem*>(data);
  ++p->evaluations;
  if (grad) {
    grad[0] = p->kx * x[0];
    grad[1] = p->ky * x[1];
  }
  return 0.5 * (p->kx * x[0] * x[0] + p->ky * x[1] * x[1]);  // Eq. 7
}

double Ellipse(unsigned n, const double* x, double* grad, void* data) {  // Eq. 8
  (void)n;
  const auto* p = static_cast<const SqpProblem*>(data);
  if (grad) {
    grad[0] = 2 * x[0] / (p->dx * p->dx);
    grad[1] = 2 * x[1] / (p->dy * p->dy);
  }
  return x[0] * x[0] / (p->dx * p->dx) + x[1] * x[1] / (p->dy * p->dy) - 1.0;
}

struct EdgeData {
  const SqpProblem* p;
  int i;
};

double Edge(unsigned n, const double* x, double* grad, void* data) {  // Eq. 9, one edge
  (void)n;
  const auto* e = static_cast<const EdgeData*>(data);
  const Eigen::Vector2d a = e->p->corners[e->i];
  const Eigen::Vector2d b = e->p->corners[(e->i + 1) % 4];
  const Eigen::Vector2d d = b - a;
  // Outward side of a counter-clockwise edge: cross(d, x - a) < 0 outside; constraint <= 0.
  if (grad) {
    grad[0] = d.y();
    grad[1] = -d.x();
  }
  return -(d.x() * (x[1] - a.y()) - d.y() * (x[0] - a.x()));
}

// One SLSQP solve at `yaw`; returns the maximum found.
double SolveSlsqp(const Patch& patch, double yaw, int* evaluations) {
  const auto d = patch.boundary().parameters();
  SqpProblem p{patch.k().x(), patch.k().y(), d[0], d[1], {}, 0};
  const double c = std::cos(yaw);
  const double s = std::sin(yaw);
  const std::vector<Eigen::Vector2d> corners = kFoot.Corners_S();
  for (int i = 0; i < 4; ++i) {
    p.corners[i] = Eigen::Vector2d(c * corners[i].x() - s * corners[i].y(),
                                   s * corners[i].x() + c * corners[i].y());
  }
  nlopt::opt opt(nlopt::LD_SLSQP, 2);
  opt.set_max_objective(Objective, &p);
  opt.add_inequality_constraint(Ellipse, &p, 1e-12);
  EdgeData edges[4] = {{&p, 0}, {&p, 1}, {&p, 2}, {&p, 3}};
  for (EdgeData& e : edges) opt.add_inequality_constraint(Edge, &e, 1e-12);
  // Box bounds on the ellipse's extent, as the original implementation had (fmincon).
  opt.set_lower_bounds({-p.dx, -p.dy});
  opt.set_upper_bounds({p.dx, p.dy});
  opt.set_xtol_abs(1e-12);
  opt.set_ftol_abs(1e-15);
  opt.set_maxeval(200);
  // The paper's start: the ellipse's highest point, on the x axis of the larger curvature.
  std::vector<double> x = {p.kx > 0 ? p.dx : 0.0, p.kx > 0 ? 0.0 : p.dy};
  double best = 0.0;
  try {
    opt.optimize(x, best);
  } catch (const std::exception&) {
    best = Objective(2, x.data(), nullptr, &p);
  }
  *evaluations = p.evaluations;
  return best;
}

void BM_SlsqpHyperbolic(benchmark::State& state) {
  const Patch patch = MakePatch(SurfaceType::kHyperbolicParaboloid);
  const std::vector<double> yaws = ValidYaws(patch);
  // Accuracy and evaluations over every yaw, and the exact method's time, outside the loop.
  double worst = 0.0;
  double evaluations = 0.0;
  for (double yaw : yaws) {
    int n = 0;
    const double sqp = SolveSlsqp(patch, yaw, &n);
    const double exact = kFoot.Localize(patch, yaw, Eigen::Vector2d::Zero(), 1e-9).delta_m;
    worst = std::max(worst, std::abs(sqp - exact));
    evaluations += n;
  }
  const int reps = 20000;
  auto t0 = std::chrono::steady_clock::now();
  for (int r = 0; r < reps; ++r) {
    benchmark::DoNotOptimize(
        kFoot.Localize(patch, yaws[r % yaws.size()], Eigen::Vector2d::Zero(), 1e-9));
  }
  const double exact_ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
      reps;
  std::size_t i = 0;
  t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    int n = 0;
    benchmark::DoNotOptimize(SolveSlsqp(patch, yaws[i++ % yaws.size()], &n));
  }
  const double slsqp_ns =
      std::chrono::duration<double, std::nano>(std::chrono::steady_clock::now() - t0).count() /
      static_cast<double>(state.iterations());
  state.counters["evals_mean"] = evaluations / static_cast<double>(yaws.size());
  state.counters["err_max_m"] = worst;
  state.counters["exact_ns"] = exact_ns;
  state.counters["ratio"] = slsqp_ns / exact_ns;
}

BENCHMARK(BM_SlsqpHyperbolic);

#endif  // FOOTHOLD_HAVE_NLOPT

}  // namespace
}  // namespace foothold

BENCHMARK_MAIN();

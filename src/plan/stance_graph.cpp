#include "plan/stance_graph.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "foothold/common/error.h"
#include "foothold/contact/foot_factory.h"
#include "plan/sole_gap.h"

namespace foothold::internal {
namespace {

// center, center +- k spacing within [lo, hi], and lo and hi themselves, increasing.
std::vector<double> LatticeValues(double lo, double hi, double center, double spacing) {
  std::vector<double> v{center};
  for (double x = center - spacing; x >= lo - 1e-12; x -= spacing) v.push_back(x);
  for (double x = center + spacing; x <= hi + 1e-12; x += spacing) v.push_back(x);
  std::sort(v.begin(), v.end());
  if (v.front() - lo > 0.25 * spacing) v.insert(v.begin(), lo);
  if (hi - v.back() > 0.25 * spacing) v.push_back(hi);
  return v;
}

constexpr double kLimitSlack = 1e-9;

// A start foot may stand this far (m) from its nominal place.
constexpr double kStartSearch_m = 0.10;

// Offsets on a lattice of `spacing` within kStartSearch_m, nearest first (0 first).
std::vector<Eigen::Vector2d> StartOffsets(double spacing) {
  std::vector<Eigen::Vector2d> offsets;
  const int n = static_cast<int>(std::floor(kStartSearch_m / spacing));
  for (int i = -n; i <= n; ++i) {
    for (int j = -n; j <= n; ++j) {
      const Eigen::Vector2d d(i * spacing, j * spacing);
      if (d.norm() <= kStartSearch_m + 1e-12) offsets.push_back(d);
    }
  }
  std::stable_sort(offsets.begin(), offsets.end(),
                   [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
                     return a.squaredNorm() < b.squaredNorm();
                   });
  return offsets;
}  // limits are tested with this slack against rounding

}  // namespace

std::string FormatMetres(double length_m) {
  char buffer[32];
  std::snprintf(buffer, sizeof(buffer), "%.2f", length_m);
  return buffer;
}

double SignedAngle(double a) {
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

StanceGraph::StanceGraph(const FootholdSource& source, const RobotModel& robot,
                         const PlanRequest& request, const PlannerOptions& options)
    : source_(source), robot_(robot), request_(request), options_(options) {
  robot.Validate();
  options.Validate();
  RequireValue(request.start_W.allFinite(), "start", request.start_W.transpose(), "must be finite");
  RequireValue(std::isfinite(request.start_yaw_rad), "start yaw", request.start_yaw_rad,
               "must be finite (rad)");
  RequireValue(request.goal_W.allFinite(), "goal", request.goal_W.transpose(), "must be finite");
  if (request.goal_yaw_rad.has_value()) {
    RequireValue(std::isfinite(*request.goal_yaw_rad), "goal yaw", *request.goal_yaw_rad,
                 "must be finite (rad)");
  }
  RequireValue(source.foot().Description() == ParseFoot(robot.foot)->Description(), "robot.foot",
               robot.foot,
               "must be the source's foot (" + source.foot().Description() +
                   "): the map or cloud source was made for that foot");
  const double to_rad = M_PI / 180.0;
  for (const double dx :
       LatticeValues(-robot.max_backward_m, robot.max_forward_m, 0.0, options.action_spacing_m)) {
    for (const double dy : LatticeValues(robot.min_width_m, robot.max_width_m, robot.stance_width_m,
                                         options.action_spacing_m)) {
      for (const double dyaw :
           LatticeValues(-robot.max_yaw_change_deg * to_rad, robot.max_yaw_change_deg * to_rad, 0.0,
                         options.action_yaw_step_deg * to_rad)) {
        actions_.push_back({dx, dy, dyaw});
      }
    }
  }
  goal_G_ = ground().Ground(request.goal_W);
  reach_m_ = std::hypot(std::max(robot.max_forward_m, robot.max_backward_m), robot.max_width_m);
  // The swing corridor: half the narrower extent of the footprint.
  double half_x = 0.0, half_y = 0.0;
  for (const Eigen::Vector2d& p : source.foot().FootprintOutline(16)) {
    half_x = std::max(half_x, std::abs(p.x()));
    half_y = std::max(half_y, std::abs(p.y()));
  }
  swing_half_width_m_ = std::min(half_x, half_y);
}

int StanceGraph::Intern(const StepFoothold& f) {
  const Eigen::Vector3d& t = f.X_WS.t();
  const double yaw = ground().Yaw(f.X_WS.R().col(0));
  // Footholds within 0.1 mm and 0.01 degree are one (coordinates clamped to +-1e14 steps, far
  // beyond any cloud, so that the rounding never overflows).
  const auto q = [](double v, double step) {
    return static_cast<std::int64_t>(std::clamp(std::round(v / step), -1e14, 1e14));
  };
  const std::array<std::int64_t, 4> key{q(t.x(), 1e-4), q(t.y(), 1e-4), q(t.z(), 1e-4),
                                        q(yaw, 1.745e-4)};
  const auto it = ids_.find(key);
  if (it != ids_.end()) return it->second;
  const int id = static_cast<int>(footholds_.size());
  footholds_.push_back(f);
  yaw_.push_back(yaw);
  height_.push_back(ground().Height(t));
  g_.push_back(ground().Ground(t));
  outline_.push_back(GroundFootprint(source_.foot(), f.X_WS, ground()));
  ids_.emplace(key, id);
  return id;
}

std::optional<int> StanceGraph::Query(const Eigen::Vector2d& g_G, double lo, double hi, double yaw,
                                      PlanStats* stats, const SolePoseFilter& accept) {
  const auto start = std::chrono::steady_clock::now();
  const std::optional<StepFoothold> f = source_.Find(g_G, lo, hi, ground().Heading(yaw), accept);
  ++stats->source_queries;
  stats->source_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!f.has_value()) return std::nullopt;
  return Intern(*f);
}

std::optional<std::array<int, 2>> StanceGraph::StartFootholds(std::string* reason) {
  const Eigen::Vector2d mid = ground().Ground(request_.start_W);
  const double yaw = request_.start_yaw_rad;
  const Eigen::Vector2d left(-std::sin(yaw), std::cos(yaw));
  double lo = -std::numeric_limits<double>::infinity(), hi = -lo;
  if (request_.start_height_given) {
    const double h = ground().Height(request_.start_W);
    const double window = std::max(robot_.max_step_up_m, robot_.max_step_down_m);
    lo = h - window;
    hi = h + window;
  }
  PlanStats stats;
  std::array<int, 2> ids{};
  for (int side = 0; side < 2; ++side) {
    const double sign = side == 0 ? 1.0 : -1.0;
    // The nominal place first, then places around it, nearest first, up to kStartSearch_m.
    const Eigen::Vector2d nominal = mid + sign * 0.5 * robot_.stance_width_m * left;
    // -1 until a place is found (a plain int: under ThreadSanitizer, GCC 12's
    // -Wmaybe-uninitialized misread an optional that was reset inside this loop).
    int found = -1;
    for (const Eigen::Vector2d& d : StartOffsets(0.025)) {
      const std::optional<int> id = Query(nominal + d, lo, hi, yaw, &stats);
      if (!id.has_value()) continue;
      // The right foot keeps its distance from the left.
      if (side == 1 &&
          (*id == ids[0] ||
           ConvexPolygonGap(outline_[static_cast<std::size_t>(ids[0])],
                            outline_[static_cast<std::size_t>(*id)]) < robot_.min_sole_gap_m)) {
        continue;
      }
      found = *id;
      break;
    }
    if (found < 0) {
      *reason = std::string("no stable foothold for the ") + (side == 0 ? "left" : "right") +
                " foot within " + FormatMetres(kStartSearch_m) + " m of its place at the start";
      return std::nullopt;
    }
    ids[static_cast<std::size_t>(side)] = found;
  }
  if (ids[0] == ids[1] ||
      ConvexPolygonGap(outline_[static_cast<std::size_t>(ids[0])],
                       outline_[static_cast<std::size_t>(ids[1])]) < robot_.min_sole_gap_m) {
    *reason = "the start footholds of the two feet overlap (closer than min_sole_gap_m)";
    return std::nullopt;
  }
  // The start stance need not keep the step limits, so the heuristic's reach covers it too.
  reach_m_ = std::max(
      reach_m_,
      (g_[static_cast<std::size_t>(ids[0])] - g_[static_cast<std::size_t>(ids[1])]).norm());
  return ids;
}

bool StanceGraph::GoalReachable(const std::array<int, 2>& start, std::string* reason) {
  const double radius = options_.goal_tolerance_m + 0.5 * robot_.max_width_m;
  const double spacing = 0.5 * options_.action_spacing_m;
  const double yaw = request_.goal_yaw_rad.value_or(request_.start_yaw_rad);
  const double inf = std::numeric_limits<double>::infinity();
  PlanStats stats;
  const int n = static_cast<int>(std::ceil(radius / spacing));
  bool near_goal = false;
  for (const double heading : {yaw, yaw + 0.5 * M_PI}) {
    for (int i = -n; i <= n && !near_goal; ++i) {
      for (int j = -n; j <= n && !near_goal; ++j) {
        const Eigen::Vector2d d(i * spacing, j * spacing);
        if (d.norm() > radius) continue;
        near_goal = Query(goal_G_ + d, -inf, inf, heading, &stats).has_value();
      }
    }
  }
  if (!near_goal) {
    *reason = "no stable foothold within " + FormatMetres(radius) +
              " m of the goal: no stance can reach it";
    return false;
  }
  const std::optional<std::vector<Eigen::Vector3d>> all = source_.AllFootholds();
  if (all.has_value() && !ChainReachesGoal(*all, start)) {
    *reason = "the goal is cut off: no chain of stable footholds, each within the robot's reach (" +
              FormatMetres(reach_m_) +
              " m) and step heights of the one before, joins the start to it";
    return false;
  }
  return true;
}

// Every plan's footholds form such a chain: each step's new foothold lies within reach_m_ (the
// largest offset the step box allows) and the step-height window of the stance foothold, so a
// flood over that relation (a superset of the steps) that never comes near the goal proves that
// no plan exists. "Near": a goal stance has a foot within goal_tolerance + reach / 2 of the goal.
bool StanceGraph::ChainReachesGoal(const std::vector<Eigen::Vector3d>& all,
                                   const std::array<int, 2>& start) {
  std::vector<Eigen::Vector2d> g;
  std::vector<double> h;
  for (const Eigen::Vector3d& p : all) {
    g.push_back(ground().Ground(p));
    h.push_back(ground().Height(p));
  }
  for (const int id : start) {
    g.push_back(g_[static_cast<std::size_t>(id)]);
    h.push_back(height_[static_cast<std::size_t>(id)]);
  }
  // Buckets of side reach_m_: a foothold's neighbours lie in the 3 x 3 buckets around it.
  const auto coord = [&](double c) { return static_cast<std::int64_t>(std::floor(c / reach_m_)); };
  std::unordered_map<std::int64_t, std::vector<std::size_t>> buckets;
  const auto key = [](std::int64_t i, std::int64_t j) { return i * 4294967296LL + j; };
  for (std::size_t i = 0; i < g.size(); ++i) {
    buckets[key(coord(g[i].x()), coord(g[i].y()))].push_back(i);
  }
  const double near_goal = options_.goal_tolerance_m + 0.5 * reach_m_;
  std::vector<char> seen(g.size(), 0);
  std::vector<std::size_t> stack{g.size() - 2, g.size() - 1};
  seen[g.size() - 2] = seen[g.size() - 1] = 1;
  while (!stack.empty()) {
    const std::size_t a = stack.back();
    stack.pop_back();
    if ((g[a] - goal_G_).norm() <= near_goal) return true;
    const std::int64_t ci = coord(g[a].x()), cj = coord(g[a].y());
    for (std::int64_t i = ci - 1; i <= ci + 1; ++i) {
      for (std::int64_t j = cj - 1; j <= cj + 1; ++j) {
        const auto it = buckets.find(key(i, j));
        if (it == buckets.end()) continue;
        for (const std::size_t b : it->second) {
          const double dz = h[b] - h[a];
          if (seen[b] || (g[b] - g[a]).norm() > reach_m_ + kLimitSlack ||
              dz > robot_.max_step_up_m + kLimitSlack ||
              dz < -robot_.max_step_down_m - kLimitSlack) {
            continue;
          }
          seen[b] = 1;
          stack.push_back(b);
        }
      }
    }
  }
  return false;
}

bool StanceGraph::SwingClear(int from, int to) {
  const std::int64_t key = (static_cast<std::int64_t>(from) << 32) | static_cast<std::uint32_t>(to);
  const auto it = swings_.find(key);
  if (it != swings_.end()) return it->second;
  const std::size_t a = static_cast<std::size_t>(from), b = static_cast<std::size_t>(to);
  const double top = source_.MaxHeightAlong(g_[a], g_[b], swing_half_width_m_);
  const bool clear = top <= std::max(height_[a], height_[b]) + robot_.swing_clearance_m;
  swings_.emplace(key, clear);
  return clear;
}

const std::vector<int>& StanceGraph::Targets(int stance, FootSide stance_side, PlanStats* stats) {
  const std::int64_t key =
      2 * static_cast<std::int64_t>(stance) + (stance_side == FootSide::kRight ? 1 : 0);
  const auto found = targets_.find(key);
  if (found != targets_.end()) return found->second;
  const std::size_t st = static_cast<std::size_t>(stance);
  const double psi = yaw_[st];
  const Eigen::Vector2d fwd(std::cos(psi), std::sin(psi));
  // y toward the swinging foot's side: left of the stance heading when the right foot stands.
  const double side = stance_side == FootSide::kRight ? 1.0 : -1.0;
  const Eigen::Vector2d lat = side * Eigen::Vector2d(-std::sin(psi), std::cos(psi));
  const double lo = height_[st] - robot_.max_step_down_m;
  const double hi = height_[st] + robot_.max_step_up_m;
  const double max_dyaw = robot_.max_yaw_change_deg * M_PI / 180.0;
  // The step limits on a foothold's ground point, height and yaw (tested on the pose before
  // the source's costly checks, and on the foothold a step is taken to).
  const auto within_limits = [&](const Eigen::Vector2d& g, double h, double yaw) {
    const Eigen::Vector2d d = g - g_[st];
    const double dx = d.dot(fwd), dy = d.dot(lat), dz = h - height_[st];
    const double dyaw = SignedAngle(yaw - psi);
    return dx >= -robot_.max_backward_m - kLimitSlack && dx <= robot_.max_forward_m + kLimitSlack &&
           dy >= robot_.min_width_m - kLimitSlack && dy <= robot_.max_width_m + kLimitSlack &&
           dz >= -robot_.max_step_down_m - kLimitSlack &&
           dz <= robot_.max_step_up_m + kLimitSlack && std::abs(dyaw) <= max_dyaw + kLimitSlack;
  };
  const SolePoseFilter accept = [&](const Pose& X_WS) {
    return within_limits(ground().Ground(X_WS.t()), ground().Height(X_WS.t()),
                         ground().Yaw(X_WS.R().col(0)));
  };
  std::vector<int> targets;
  for (const Action& a : actions_) {
    const std::optional<int> id =
        Query(g_[st] + a.dx * fwd + a.dy * lat, lo, hi, psi + a.dyaw, stats, accept);
    if (!id.has_value() || *id == stance) continue;
    const std::size_t f = static_cast<std::size_t>(*id);
    if (!within_limits(g_[f], height_[f], yaw_[f])) continue;
    if (ConvexPolygonGap(outline_[f], outline_[st]) < robot_.min_sole_gap_m) continue;
    if (std::find(targets.begin(), targets.end(), *id) == targets.end()) targets.push_back(*id);
  }
  return targets_.emplace(key, std::move(targets)).first->second;
}

void StanceGraph::Successors(const Stance& s, std::vector<Edge>* edges, PlanStats* stats) {
  edges->clear();
  stats->steps_tried += actions_.size();
  const std::size_t sw = static_cast<std::size_t>(s.swing);
  const StepCost& c = robot_.cost;
  const FootSide swing_side = s.stance_side == FootSide::kLeft ? FootSide::kRight : FootSide::kLeft;
  // A foothold reached by several actions is one edge (its cost depends on the footholds alone).
  for (const int id : Targets(s.stance, s.stance_side, stats)) {
    if (!SwingClear(s.swing, id)) continue;
    const std::size_t f = static_cast<std::size_t>(id);
    const double cost = c.distance_weight * (g_[f] - g_[sw]).norm() + c.step_cost +
                        c.height_weight * std::abs(height_[f] - height_[sw]) +
                        c.yaw_weight * std::abs(SignedAngle(yaw_[f] - yaw_[sw])) +
                        c.score_weight * (1.0 - std::clamp(footholds_[f].score, 0.0, 1.0));
    edges->push_back({Stance{id, s.stance, swing_side}, cost});
  }
}

Eigen::Vector2d StanceGraph::Midpoint(const Stance& s) const {
  return 0.5 * (g_[static_cast<std::size_t>(s.stance)] + g_[static_cast<std::size_t>(s.swing)]);
}

double StanceGraph::GoalDistance(const Stance& s) const { return (Midpoint(s) - goal_G_).norm(); }

bool StanceGraph::AtGoal(const Stance& s) const {
  if (GoalDistance(s) > options_.goal_tolerance_m) return false;
  if (!request_.goal_yaw_rad.has_value()) return true;
  const double a = yaw_[static_cast<std::size_t>(s.stance)];
  const double b = yaw_[static_cast<std::size_t>(s.swing)];
  const double mean = std::atan2(std::sin(a) + std::sin(b), std::cos(a) + std::cos(b));
  return std::abs(SignedAngle(mean - *request_.goal_yaw_rad)) <=
         options_.goal_yaw_tolerance_deg * M_PI / 180.0;
}

double StanceGraph::Heuristic(const Stance& s) const {
  const double D = std::max(0.0, GoalDistance(s) - options_.goal_tolerance_m);
  return robot_.cost.distance_weight * 2.0 * D + robot_.cost.step_cost * std::ceil(D / reach_m_);
}

}  // namespace foothold::internal

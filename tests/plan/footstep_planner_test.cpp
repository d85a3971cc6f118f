#include "foothold/plan/footstep_planner.h"

#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <stdexcept>
#include <unordered_map>

#include <gtest/gtest.h>

#include "foothold/contact/foot_factory.h"
#include "plan/sole_gap.h"
#include "plan/stance_graph.h"
#include "support/map_entry.h"

namespace foothold {
namespace {

// A stable flat foothold of the map: a level disc of radius_m at (x, y, z).
MapPatch FlatEntry(double x, double y, double z, double score, double radius_m = 0.14) {
  return test::StableLevelDisc(Eigen::Vector3d(x, y, z), radius_m, score);
}

// A field of level discs every `spacing` m over [x0, x1] x [y0, y1] at height z(x, y).
PatchMap Field(double x0, double x1, double y0, double y1, double spacing,
               const std::function<double(double, double)>& z,
               const std::function<bool(double, double)>& keep = {}) {
  PatchMap map(Eigen::Vector3d::UnitZ(), 0.5 * spacing);
  for (double x = x0; x <= x1 + 1e-9; x += spacing) {
    for (double y = y0; y <= y1 + 1e-9; y += spacing) {
      if (keep && !keep(x, y)) continue;
      map.Insert(FlatEntry(x, y, z(x, y), 0.8 + 0.2 * std::cos(7.0 * x + 3.0 * y)));
    }
  }
  return map;
}

PlanRequest Request(double sx, double sy, double gx, double gy) {
  PlanRequest r;
  r.start_W = Eigen::Vector3d(sx, sy, 0.0);
  r.goal_W = Eigen::Vector3d(gx, gy, 0.0);
  return r;
}

// Every rule the planner promises, checked on the plan's footholds.
void ExpectPlanKeepsTheRules(const PlanResult& plan, const RobotModel& robot,
                             const FootholdSource& source) {
  ASSERT_GE(plan.steps.size(), 2u);
  EXPECT_EQ(plan.steps[0].side, FootSide::kLeft);
  EXPECT_EQ(plan.steps[1].side, FootSide::kRight);
  const GroundFrame& G = source.ground();
  double total = 0.0;
  for (std::size_t i = 2; i < plan.steps.size(); ++i) {
    const Footstep& step = plan.steps[i];
    // The stance foot is the other foot's latest placement.
    const Footstep* stance = nullptr;
    const Footstep* before = nullptr;  // this foot's previous placement
    for (std::size_t j = i; j-- > 0;) {
      if (stance == nullptr && plan.steps[j].side != step.side) stance = &plan.steps[j];
      if (before == nullptr && plan.steps[j].side == step.side) before = &plan.steps[j];
    }
    ASSERT_NE(stance, nullptr);
    ASSERT_NE(before, nullptr);
    if (i > 2) {
      EXPECT_NE(step.side, plan.steps[i - 1].side) << "feet alternate, step " << i;
    }
    const Pose& S = stance->foothold.X_WS;
    const Pose& F = step.foothold.X_WS;
    const double psi = G.Yaw(S.R().col(0));
    const Eigen::Vector2d fwd(std::cos(psi), std::sin(psi));
    const double side = stance->side == FootSide::kRight ? 1.0 : -1.0;
    const Eigen::Vector2d lat = side * Eigen::Vector2d(-std::sin(psi), std::cos(psi));
    const Eigen::Vector2d d = G.Ground(F.t()) - G.Ground(S.t());
    const double dz = G.Height(F.t()) - G.Height(S.t());
    const double slack = 1e-9;
    EXPECT_LE(d.dot(fwd), robot.max_forward_m + slack) << "step " << i;
    EXPECT_GE(d.dot(fwd), -robot.max_backward_m - slack) << "step " << i;
    EXPECT_LE(d.dot(lat), robot.max_width_m + slack) << "step " << i;
    EXPECT_GE(d.dot(lat), robot.min_width_m - slack) << "step " << i;
    EXPECT_LE(dz, robot.max_step_up_m + slack) << "step " << i;
    EXPECT_GE(dz, -robot.max_step_down_m - slack) << "step " << i;
    EXPECT_LE(std::abs(internal::SignedAngle(G.Yaw(F.R().col(0)) - psi)),
              robot.max_yaw_change_deg * M_PI / 180.0 + slack)
        << "step " << i;
    const std::unique_ptr<Foot> foot = ParseFoot(robot.foot);
    EXPECT_GE(internal::ConvexPolygonGap(internal::GroundFootprint(*foot, F, G),
                                         internal::GroundFootprint(*foot, S, G)),
              robot.min_sole_gap_m - slack)
        << "step " << i;
    const Pose& B = before->foothold.X_WS;
    const double top = source.MaxHeightAlong(G.Ground(B.t()), G.Ground(F.t()), 0.05);
    EXPECT_LE(top, std::max(G.Height(B.t()), G.Height(F.t())) + robot.swing_clearance_m + slack)
        << "step " << i;
    EXPECT_GT(step.cost, 0.0);
    total += step.cost;
  }
  EXPECT_NEAR(total, plan.cost, 1e-9);
}

TEST(FootstepPlanner, WalksAcrossAFlatFieldWithinEveryLimit) {
  const PatchMap map = Field(0.0, 3.0, -0.6, 0.6, 0.05, [](double, double) { return 0.0; });
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const auto source = MakeMapFootholdSource(map, *foot);
  const RobotModel robot;
  const PlanResult plan = PlanFootsteps(*source, robot, Request(0.2, 0.0, 2.8, 0.0));
  ASSERT_EQ(plan.status, PlanStatus::kFound) << plan.reason;
  ExpectPlanKeepsTheRules(plan, robot, *source);
  EXPECT_LE(plan.closest_distance_m, PlannerOptions{}.goal_tolerance_m);
  // 2.6 m at most 0.35 m of stance-foot reach a step: each foot moves at most 0.70 m a step.
  EXPECT_GE(plan.steps.size() - 2, 6u);
  EXPECT_LE(plan.steps.size() - 2, 16u);
}

TEST(FootstepPlanner, ClimbsStairsWithinTheStepHeight) {
  // Treads 0.30 m deep rising 0.12 m from x = 1.0 m.
  const auto z = [](double x, double) {
    return x < 1.0 ? 0.0 : 0.12 * std::min(4.0, std::floor((x - 1.0) / 0.3) + 1.0);
  };
  const PatchMap map = Field(0.0, 2.6, -0.4, 0.4, 0.05, z);
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const auto source = MakeMapFootholdSource(map, *foot);
  const RobotModel robot;
  const PlanResult plan = PlanFootsteps(*source, robot, Request(0.3, 0.0, 2.4, 0.0));
  ASSERT_EQ(plan.status, PlanStatus::kFound) << plan.reason;
  ExpectPlanKeepsTheRules(plan, robot, *source);
  EXPECT_NEAR(plan.steps.back().foothold.X_WS.t().z(), 0.48, 1e-9);
}

TEST(FootstepPlanner, RefusesAGoalBehindAWallQuickly) {
  // A wall 0.5 m high and 0.6 m thick across the whole field: its top is too high to step on
  // and too wide to step over.
  const auto z = [](double x, double) { return x > 1.2 && x < 1.8 ? 0.5 : 0.0; };
  const PatchMap map = Field(0.0, 3.0, -0.6, 0.6, 0.05, z);
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const auto source = MakeMapFootholdSource(map, *foot);
  const PlanResult plan = PlanFootsteps(*source, RobotModel{}, Request(0.3, 0.0, 2.6, 0.0));
  EXPECT_EQ(plan.status, PlanStatus::kGoalCutOff);
  EXPECT_NE(plan.reason.find("the goal is cut off: no chain of stable footholds"),
            std::string::npos)
      << plan.reason;
  EXPECT_EQ(plan.stats.expansions, 0u);
  // A low kerb (0.10 m) of the same width is climbed.
  const auto kerb = [](double x, double) { return x > 1.2 && x < 1.8 ? 0.1 : 0.0; };
  const PatchMap low = Field(0.0, 3.0, -0.6, 0.6, 0.05, kerb);
  const auto low_source = MakeMapFootholdSource(low, *foot);
  const PlanResult over = PlanFootsteps(*low_source, RobotModel{}, Request(0.3, 0.0, 2.6, 0.0));
  EXPECT_EQ(over.status, PlanStatus::kFound) << over.reason;
  // A search that runs out says how close it came: the wall behind a narrow opening that the
  // chain test lets through but the feet cannot use (a gap 0.12 m wide).
  const auto slot = [](double x, double y) {
    return x > 1.2 && x < 1.8 && std::abs(y) > 0.06 ? 0.5 : 0.0;
  };
  const PatchMap slotted = Field(0.0, 3.0, -0.6, 0.6, 0.05, slot);
  const auto slot_source = MakeMapFootholdSource(slotted, *foot);
  PlannerOptions budget;
  budget.max_expansions = 2000;
  const PlanResult stuck =
      PlanFootsteps(*slot_source, RobotModel{}, Request(0.3, 0.0, 2.6, 0.0), budget);
  EXPECT_NE(stuck.status, PlanStatus::kFound);
  EXPECT_LT(stuck.closest_W.x(), 1.3);
  EXPECT_NEAR(stuck.closest_distance_m,
              (stuck.closest_W.head<2>() - Eigen::Vector2d(2.6, 0)).norm(), 1e-9);
}

TEST(FootstepPlanner, SaysWhenTheGoalOrTheStartHasNoFoothold) {
  const PatchMap map = Field(0.0, 1.5, -0.5, 0.5, 0.05, [](double, double) { return 0.0; });
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const auto source = MakeMapFootholdSource(map, *foot);
  const PlanResult cut_off = PlanFootsteps(*source, RobotModel{}, Request(0.3, 0.0, 4.0, 0.0));
  EXPECT_EQ(cut_off.status, PlanStatus::kGoalCutOff);
  EXPECT_NE(cut_off.reason.find("no stable foothold within"), std::string::npos);
  EXPECT_EQ(cut_off.stats.expansions, 0u);
  const PlanResult no_start = PlanFootsteps(*source, RobotModel{}, Request(-3.0, 0.0, 1.0, 0.0));
  EXPECT_EQ(no_start.status, PlanStatus::kNoStart);
  EXPECT_NE(no_start.reason.find("left foot"), std::string::npos) << no_start.reason;
  EXPECT_TRUE(no_start.steps.empty());
}

TEST(FootstepPlanner, StopsAtTheExpansionBudget) {
  const PatchMap map = Field(0.0, 3.0, -0.6, 0.6, 0.05, [](double, double) { return 0.0; });
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const auto source = MakeMapFootholdSource(map, *foot);
  PlannerOptions options;
  options.max_expansions = 3;
  const PlanResult plan = PlanFootsteps(*source, RobotModel{}, Request(0.2, 0, 2.8, 0), options);
  EXPECT_EQ(plan.status, PlanStatus::kExpansionLimit);
  EXPECT_EQ(plan.stats.expansions, 3u);
  EXPECT_NE(plan.reason.find("max_expansions = 3"), std::string::npos) << plan.reason;
}

TEST(FootstepPlanner, ReachesAGoalHeading) {
  const PatchMap map = Field(0.0, 2.0, -1.0, 1.0, 0.05, [](double, double) { return 0.0; });
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const auto source = MakeMapFootholdSource(map, *foot);
  PlanRequest request = Request(0.3, 0.0, 1.2, 0.6);
  request.goal_yaw_rad = M_PI / 2;
  const PlanResult plan = PlanFootsteps(*source, RobotModel{}, request);
  ASSERT_EQ(plan.status, PlanStatus::kFound) << plan.reason;
  const GroundFrame& G = source->ground();
  const std::size_t n = plan.steps.size();
  const double a = G.Yaw(plan.steps[n - 1].foothold.X_WS.R().col(0));
  const double b = G.Yaw(plan.steps[n - 2].foothold.X_WS.R().col(0));
  const double mean = std::atan2(std::sin(a) + std::sin(b), std::cos(a) + std::cos(b));
  EXPECT_LE(std::abs(internal::SignedAngle(mean - M_PI / 2)), 20.0 * M_PI / 180.0 + 1e-9);
}

// The cheapest cost to the goal over the whole stance graph, by Dijkstra's algorithm run until
// every reachable stance is settled: an exhaustive search, independent of the planner's
// heuristic, open-list order and early stop.
double ExhaustiveCost(internal::StanceGraph* graph) {
  std::string reason;
  const auto start = graph->StartFootholds(&reason);
  EXPECT_TRUE(start.has_value()) << reason;
  if (!start.has_value()) return std::numeric_limits<double>::infinity();
  std::unordered_map<internal::Stance, double, internal::StanceHash> dist;
  using Item = std::pair<double, int>;
  std::vector<internal::Stance> stances;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> open;
  const auto relax = [&](const internal::Stance& s, double d) {
    const auto it = dist.find(s);
    if (it != dist.end() && it->second <= d) return;
    dist[s] = d;
    stances.push_back(s);
    open.push({d, static_cast<int>(stances.size() - 1)});
  };
  relax({(*start)[0], (*start)[1], FootSide::kLeft}, 0.0);
  relax({(*start)[1], (*start)[0], FootSide::kRight}, 0.0);
  double best = std::numeric_limits<double>::infinity();
  PlanStats stats;
  std::vector<internal::Edge> edges;
  while (!open.empty()) {
    const auto [d, i] = open.top();
    open.pop();
    const internal::Stance s = stances[static_cast<std::size_t>(i)];
    if (d > dist.at(s)) continue;
    if (graph->AtGoal(s)) {
      best = std::min(best, d);
      continue;  // a plan ends at its first goal stance
    }
    graph->Successors(s, &edges, &stats);
    for (const internal::Edge& e : edges) relax(e.to, d + e.cost);
  }
  return best;
}

TEST(FootstepPlanner, EqualsAnExhaustiveSearchOnSmallMaps) {
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  PlannerOptions options;
  options.heuristic_weight = 1.0;
  options.action_spacing_m = 0.12;
  options.action_yaw_step_deg = 20.0;
  int found = 0;
  for (int trial = 0; trial < 12; ++trial) {
    // Every third trial turns the feet too (a larger graph, so on a smaller field).
    RobotModel robot;
    const bool turning = trial % 3 == 2;
    robot.max_yaw_change_deg = turning ? 20.0 : 0.0;
    // Small level fields with holes, different for each trial (neighbouring discs overlap, so
    // they share one height: a disc beside a higher one would hold no clear sole).
    const auto z = [trial](double, double) { return 0.02 * trial; };
    const auto keep = [trial](double x, double y) {
      return std::fmod(std::abs(13.0 * x + 7.0 * y + 3.0 * trial), 1.0) > 0.2;
    };
    const PatchMap map = Field(0.0, turning ? 0.7 : 1.0, -0.3, 0.3, 0.1, z, keep);
    const auto source = MakeMapFootholdSource(map, *foot);
    const PlanRequest request = Request(0.1, 0.0, turning ? 0.6 : 0.9, 0.05 * (trial % 2));
    const PlanResult plan = PlanFootsteps(*source, robot, request, options);
    internal::StanceGraph graph(*source, robot, request, options);
    const double exhaustive = ExhaustiveCost(&graph);
    if (plan.status == PlanStatus::kFound) {
      ++found;
      EXPECT_NEAR(plan.cost, exhaustive, 1e-9) << "trial " << trial;
      ExpectPlanKeepsTheRules(plan, robot, *source);
    } else {
      EXPECT_EQ(exhaustive, std::numeric_limits<double>::infinity()) << "trial " << trial;
    }
    // A weighted search costs at most w times the best.
    PlannerOptions weighted = options;
    weighted.heuristic_weight = 2.5;
    const PlanResult fast = PlanFootsteps(*source, robot, request, weighted);
    EXPECT_EQ(fast.status, plan.status) << "trial " << trial;
    if (fast.status == PlanStatus::kFound) {
      EXPECT_LE(fast.cost, 2.5 * exhaustive + 1e-9);
    }
  }
  EXPECT_GE(found, 6);
}

TEST(FootstepPlanner, IsDeterministic) {
  const PatchMap map = Field(
      0.0, 2.0, -0.6, 0.6, 0.05, [](double, double) { return 0.0; },
      [](double x, double y) { return std::fmod(std::abs(11.0 * x + 5.0 * y), 1.0) > 0.3; });
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const PlanRequest request = Request(0.2, 0.1, 1.8, -0.2);
  const auto a = PlanFootsteps(*MakeMapFootholdSource(map, *foot), RobotModel{}, request);
  const auto b = PlanFootsteps(*MakeMapFootholdSource(map, *foot), RobotModel{}, request);
  ASSERT_EQ(a.status, PlanStatus::kFound);
  ASSERT_EQ(a.steps.size(), b.steps.size());
  for (std::size_t i = 0; i < a.steps.size(); ++i) {
    EXPECT_EQ(a.steps[i].foothold.X_WS.t(), b.steps[i].foothold.X_WS.t());
    EXPECT_EQ(a.steps[i].foothold.X_WS.r(), b.steps[i].foothold.X_WS.r());
  }
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.stats.expansions, b.stats.expansions);
}

TEST(FootstepPlanner, RejectsBadInputsNamingTheField) {
  const PatchMap map = Field(0.0, 1.0, -0.3, 0.3, 0.05, [](double, double) { return 0.0; });
  const std::unique_ptr<Foot> foot = ParseFoot("rect:0.2x0.1");
  const auto source = MakeMapFootholdSource(map, *foot);
  const auto message = [&](const RobotModel& robot, const PlanRequest& request,
                           const PlannerOptions& options) {
    try {
      PlanFootsteps(*source, robot, request, options);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("no throw");
  };
  const PlanRequest ok = Request(0.2, 0, 0.8, 0);
  PlannerOptions o;
  o.heuristic_weight = 0.5;
  EXPECT_NE(message({}, ok, o).find("heuristic_weight = 0.5"), std::string::npos);
  o = {};
  o.goal_tolerance_m = 0.0;
  EXPECT_NE(message({}, ok, o).find("goal_tolerance_m = 0"), std::string::npos);
  o = {};
  o.max_expansions = 0;
  EXPECT_NE(message({}, ok, o).find("max_expansions = 0"), std::string::npos);
  PlanRequest bad = ok;
  bad.goal_W.x() = std::nan("");
  EXPECT_NE(message({}, bad, {}).find("goal"), std::string::npos);
  RobotModel other;
  other.foot = "sphere:0.03";
  EXPECT_NE(message(other, ok, {}).find("robot.foot = sphere:0.03"), std::string::npos)
      << message(other, ok, {});
  FootholdSourceOptions so;
  so.snap_radius_m = -1.0;
  EXPECT_THROW(MakeMapFootholdSource(map, *foot, so), std::invalid_argument);
}

}  // namespace
}  // namespace foothold

#include "foothold/map/patch_map.h"

#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

namespace foothold {
namespace {

MapPatch MakeFoothold(const Eigen::Vector3d& p_W, double score, const Eigen::Vector3d& heading_W) {
  MapPatch m{Patch(SurfaceType::kPlane, Eigen::Vector2d::Zero(), Boundary::Circle(0.1),
                   Pose(Eigen::Vector3d::Zero(), p_W)),
             p_W, heading_W, score};
  m.extra = {{"id", 7}};
  return m;
}

PatchMap RandomMap(std::mt19937& rng, const Eigen::Vector3d& up, int n) {
  std::uniform_real_distribution<double> pos(-2.0, 2.0);
  std::uniform_real_distribution<double> score(0.0, 1.0);
  PatchMap map(up, 0.15);
  for (int i = 0; i < n; ++i) {
    map.Insert(MakeFoothold(Eigen::Vector3d(pos(rng), pos(rng), pos(rng)), score(rng),
                            Eigen::Vector3d(pos(rng), pos(rng), pos(rng))));
  }
  return map;
}

TEST(PatchMap, GroundBasisIsOrthonormalWithUp) {
  const Eigen::Vector3d up = Eigen::Vector3d(0.2, -1.0, 0.3).normalized();
  PatchMap map(up * 3.0, 0.1);
  EXPECT_NEAR(map.up_W().norm(), 1.0, 1e-15);
  // Moving along up does not change ground coordinates; moving in the plane changes them by the
  // same distance.
  const Eigen::Vector3d p(0.4, 0.5, -0.6);
  EXPECT_LT((map.Ground(p + 2.0 * up) - map.Ground(p)).norm(), 1e-14);
  const Eigen::Vector3d in_plane = up.cross(Eigen::Vector3d::UnitX()).normalized();
  EXPECT_NEAR((map.Ground(p + 0.3 * in_plane) - map.Ground(p)).norm(), 0.3, 1e-14);
}

TEST(PatchMap, CellKeepsTheHighestScoreAndTheFirstOnTies) {
  PatchMap map(Eigen::Vector3d::UnitZ(), 0.5);
  EXPECT_TRUE(map.Insert(MakeFoothold({0.1, 0.1, 0}, 0.5, Eigen::Vector3d::UnitX())));
  EXPECT_FALSE(map.Insert(MakeFoothold({0.2, 0.2, 1}, 0.5, Eigen::Vector3d::UnitX())));
  EXPECT_FALSE(map.Insert(MakeFoothold({0.3, 0.2, 1}, 0.4, Eigen::Vector3d::UnitX())));
  EXPECT_TRUE(map.Insert(MakeFoothold({0.4, 0.4, 2}, 0.9, Eigen::Vector3d::UnitX())));
  EXPECT_TRUE(map.Insert(MakeFoothold({0.6, 0.4, 2}, 0.1, Eigen::Vector3d::UnitX())));
  ASSERT_EQ(map.patches().size(), 2u);
  EXPECT_EQ(map.patches()[0].score, 0.9);
  EXPECT_EQ(map.patches()[0].p_W.z(), 2.0);
}

TEST(PatchMap, FindGivesTheFootholdOfACell) {
  PatchMap map(Eigen::Vector3d::UnitZ(), 0.5);
  EXPECT_FALSE(map.Find({0.1, 0.1, 0}).has_value());
  map.Insert(MakeFoothold({0.1, 0.1, 0}, 0.5, Eigen::Vector3d::UnitX()));
  map.Insert(MakeFoothold({0.7, 0.1, 0}, 0.5, Eigen::Vector3d::UnitX()));
  EXPECT_EQ(map.Find({0.4, 0.4, 3}), std::optional<std::size_t>(0));
  EXPECT_EQ(map.Find({0.6, 0.0, 0}), std::optional<std::size_t>(1));
  EXPECT_FALSE(map.Find({-0.1, 0.1, 0}).has_value());
  EXPECT_THROW(map.Find({std::nan(""), 0, 0}), std::invalid_argument);
}

TEST(PatchMap, QueriesMatchBruteForce) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> pos(-2.5, 2.5);
  std::uniform_real_distribution<double> radius(0.0, 1.5);
  for (const Eigen::Vector3d& up : {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(0, -1, 0),
                                    Eigen::Vector3d(1, 2, 3).normalized()}) {
    for (int n : {5, 300}) {
      const PatchMap map = RandomMap(rng, up, n);
      for (int q = 0; q < 200; ++q) {
        const Eigen::Vector3d c(pos(rng), pos(rng), pos(rng));
        const double r = radius(rng);
        std::vector<std::pair<double, std::size_t>> expected;
        for (std::size_t i = 0; i < map.patches().size(); ++i) {
          const double d = (map.Ground(map.patches()[i].p_W) - map.Ground(c)).norm();
          if (d <= r) expected.emplace_back(d, i);
        }
        std::sort(expected.begin(), expected.end());
        const std::vector<std::size_t> near = map.Near(c, r);
        ASSERT_EQ(near.size(), expected.size());
        for (std::size_t i = 0; i < near.size(); ++i) EXPECT_EQ(near[i], expected[i].second);

        const Eigen::Vector2d lo = map.Ground(c);
        const Eigen::Vector2d hi = lo + Eigen::Vector2d(r, 0.5 * r);
        std::vector<std::size_t> in_box;
        for (std::size_t i = 0; i < map.patches().size(); ++i) {
          const Eigen::Vector2d g = map.Ground(map.patches()[i].p_W);
          if (g.x() >= lo.x() && g.y() >= lo.y() && g.x() <= hi.x() && g.y() <= hi.y()) {
            in_box.push_back(i);
          }
        }
        EXPECT_EQ(map.InRegion(lo, hi), in_box);
      }
    }
  }
}

TEST(PatchMap, BestNearWeighsScoreDistanceAndHeading) {
  PatchMap map(Eigen::Vector3d::UnitZ(), 0.1);
  map.Insert(MakeFoothold({0.0, 0.0, 0}, 0.8, Eigen::Vector3d::UnitY()));  // close, turned
  map.Insert(MakeFoothold({0.3, 0.0, 0}, 0.8, Eigen::Vector3d::UnitX()));  // farther, aligned
  map.Insert(MakeFoothold({5.0, 0.0, 0}, 1.0, Eigen::Vector3d::UnitX()));  // out of range
  const auto best = map.BestNear(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitX(), 1.0);
  ASSERT_TRUE(best.has_value());
  EXPECT_EQ(map.patches()[*best].p_W.x(), 0.3);
  // A heading turned by pi is the same for a sole.
  const auto back = map.BestNear(Eigen::Vector3d::Zero(), -Eigen::Vector3d::UnitX(), 1.0);
  EXPECT_EQ(back, best);
  EXPECT_FALSE(map.BestNear(Eigen::Vector3d(20, 0, 0), Eigen::Vector3d::UnitX(), 1.0).has_value());
}

TEST(PatchMap, JsonRoundTripKeepsEverything) {
  std::mt19937 rng(5);
  const PatchMap map = RandomMap(rng, Eigen::Vector3d(0, 0.3, 1).normalized(), 50);
  const PatchMap back = PatchMap::FromJson(nlohmann::json::parse(map.ToJson().dump()));
  ASSERT_EQ(back.patches().size(), map.patches().size());
  EXPECT_EQ(back.up_W(), map.up_W());
  EXPECT_EQ(back.cell_size_m(), map.cell_size_m());
  for (std::size_t i = 0; i < map.patches().size(); ++i) {
    EXPECT_EQ(back.patches()[i].p_W, map.patches()[i].p_W);
    EXPECT_EQ(back.patches()[i].heading_W, map.patches()[i].heading_W);
    EXPECT_EQ(back.patches()[i].score, map.patches()[i].score);
    EXPECT_EQ(back.patches()[i].extra, map.patches()[i].extra);
  }
  EXPECT_EQ(back.ToJson(), map.ToJson());
}

TEST(PatchMap, BadInputsThrowNamingTheField) {
  const auto expect_message = [](auto&& f, const std::string& text) {
    try {
      f();
      ADD_FAILURE() << "no exception; expected " << text;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(text), std::string::npos) << e.what();
    }
  };
  expect_message([] { PatchMap(Eigen::Vector3d::Zero(), 0.1); }, "up");
  expect_message([] { PatchMap(Eigen::Vector3d::UnitZ(), 0.0); }, "cell_size");
  expect_message([] { PatchMap(Eigen::Vector3d::UnitZ(), std::nan("")); }, "cell_size");
  PatchMap map(Eigen::Vector3d::UnitZ(), 0.1);
  expect_message(
      [&] {
        map.Insert(MakeFoothold({0, 0, 0}, std::nan(""), Eigen::Vector3d::UnitX()));
      },
      "score");
  expect_message([&] { map.Near(Eigen::Vector3d::Zero(), -1.0); }, "radius");
  expect_message([&] { map.BestNear(Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitZ(), 1.0); },
                 "heading");
  nlohmann::json j = map.ToJson();
  j["patches"] = {{{"surface", "plane"}}};
  expect_message([&] { PatchMap::FromJson(j); }, "patches[0]");
  j = map.ToJson();
  j["up"] = {1, "x", 0};
  expect_message([&] { PatchMap::FromJson(j); }, "up[1]");
  expect_message([] { PatchMap::FromJson(nlohmann::json::array()); }, "map");
}

}  // namespace
}  // namespace foothold

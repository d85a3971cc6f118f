// NeighborhoodIndex queries from several threads at once (documented as safe): each thread's
// answers must equal the same queries made from one thread, for both search methods. Built and
// run under ThreadSanitizer by scripts/test.sh (files named *_threads_test.cpp).
#include <cstddef>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Core>

#include "foothold/fitting/neighborhood.h"
#include "support/depth_camera_sim.h"

namespace foothold {
namespace {

using Answers = std::vector<std::vector<std::size_t>>;

std::vector<Eigen::Vector3d> Centres(const PointCloud& cloud, int count, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_int_distribution<std::size_t> pick(0, cloud.points.size() - 1);
  std::vector<Eigen::Vector3d> centres;
  while (static_cast<int>(centres.size()) < count) {
    const Eigen::Vector3f& p = cloud.points[pick(rng)];
    if (IsValidPoint(p)) centres.push_back(p.cast<double>());
  }
  return centres;
}

Answers Query(const NeighborhoodIndex& index, const std::vector<Eigen::Vector3d>& centres) {
  Answers out;
  std::vector<std::size_t> indices;  // reused, as a worker would
  for (const Eigen::Vector3d& c : centres) {
    index.Radius(c, 0.05, &indices);
    out.push_back(indices);
  }
  return out;
}

void ExpectSameFromThreads(NeighborhoodSearch method) {
  const PointCloud cloud =
      test::RenderDepth(test::SimCamera{}, test::DefaultScene(), 0.05, 0.002, 11);
  const NeighborhoodIndex index(cloud, method);
  constexpr int kThreads = 4;
  std::vector<std::vector<Eigen::Vector3d>> centres;
  std::vector<Answers> expected;
  for (int t = 0; t < kThreads; ++t) {
    centres.push_back(Centres(cloud, 40, 100 + t));
    expected.push_back(Query(index, centres.back()));
  }
  std::vector<Answers> got(kThreads);
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&, t] { got[t] = Query(index, centres[t]); });
  }
  for (std::thread& thread : threads) thread.join();
  for (int t = 0; t < kThreads; ++t) {
    EXPECT_EQ(got[t], expected[t]) << "thread " << t;
    std::size_t found = 0;
    for (const std::vector<std::size_t>& a : got[t]) found += a.size();
    EXPECT_GT(found, 0u) << "thread " << t << " found no points: the test would prove nothing";
  }
}

TEST(NeighborhoodThreads, KdTreeQueriesFromSeveralThreadsAgree) {
  ExpectSameFromThreads(NeighborhoodSearch::kKdTree);
}

TEST(NeighborhoodThreads, ImageWindowQueriesFromSeveralThreadsAgree) {
  ExpectSameFromThreads(NeighborhoodSearch::kImageWindow);
}

}  // namespace
}  // namespace foothold

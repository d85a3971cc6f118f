// The containment and yaw-interval queries allocate nothing but RectangleYawIntervals' result.
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>

#include <gtest/gtest.h>

#include "contact/random_cases.h"
#include "foothold/contact/yaw_intervals.h"

namespace {
std::atomic<long> g_allocations{0};
}  // namespace

// Count every allocation made through operator new in this test program. (GCC, seeing the
// replaced operator delete inlined, takes its free() for a mismatch with the operator new
// whose result it releases; they are this same pair.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
#endif
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace foothold {
namespace {

TEST(Allocation, OnlyTheResultVector) {
  std::mt19937 rng(17);
  for (BoundaryType type : testing::kAllBoundaryTypes) {
    for (int n = 0; n < 200; ++n) {
      const Boundary b = testing::RandomBoundary(rng, type);
      const Eigen::Vector2d o =
          n % 4 == 0 ? Eigen::Vector2d::Zero() : testing::RandomPointInside(rng, b);
      const double r = b.CircumscribedRadius();
      const double hx = testing::Uniform(rng, 0.05, 0.6) * r;
      const double hy = testing::Uniform(rng, 0.05, 0.6) * r;
      const long before = g_allocations.load();
      const std::vector<YawInterval> v = RectangleYawIntervals(b, hx, hy, o);
      const long during = g_allocations.load() - before;
      EXPECT_EQ(during, v.empty() ? 0 : 1) << ToString(type) << " " << n;
      const long again = g_allocations.load();
      bool sink = RectangleContained(b, hx, hy, 0.3, o);
      sink = DiskContained(b, hy, o) || sink;
      sink = YawInIntervals(v, 1.0) || sink;
      EXPECT_EQ(g_allocations.load(), again) << ToString(type) << " " << n << sink;
    }
  }
}

}  // namespace
}  // namespace foothold

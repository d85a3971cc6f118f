#include "fitting/inscribed_quad.h"

#include "fitting/convex_hull.h"
#include "foothold/common/error.h"

namespace foothold::internal {

std::array<Eigen::Vector2d, 4> MaxAreaInscribedQuad(std::span<const Eigen::Vector2d> hull) {
  const std::size_t h = hull.size();
  RequireValue(h >= 4, "hull.size", h, "a quadrilateral needs a hull of at least 4 vertices");
  const auto at = [&](std::size_t i) -> const Eigen::Vector2d& { return hull[i % h]; };
  double best = -1.0;
  std::array<std::size_t, 4> best_index = {0, 1, 2, 3};
  for (std::size_t i = 0; i < h; ++i) {
    std::size_t j = i + 1;  // on the arc (i, k)
    std::size_t l = i + 3;  // on the arc (k, i + h)
    for (std::size_t k = i + 2; k + 1 < i + h; ++k) {
      if (j >= k) j = k - 1;
      while (j + 1 < k &&
             Orientation(at(i), at(j + 1), at(k)) >= Orientation(at(i), at(j), at(k))) {
        ++j;
      }
      if (l <= k) l = k + 1;
      while (l + 1 < i + h &&
             Orientation(at(k), at(l + 1), at(i)) >= Orientation(at(k), at(l), at(i))) {
        ++l;
      }
      const double area = Orientation(at(i), at(j), at(k)) + Orientation(at(k), at(l), at(i));
      if (area > best) {
        best = area;
        best_index = {i % h, j % h, k % h, l % h};
      }
    }
  }
  return {hull[best_index[0]], hull[best_index[1]], hull[best_index[2]], hull[best_index[3]]};
}

}  // namespace foothold::internal

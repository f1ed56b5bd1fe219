#include "femesh/mesh/project_nodes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>

#include "femesh/core/error.hpp"

namespace femesh {

double project_nodes(const ClosestPointIndex& surface, const std::vector<Index>& which,
                     std::vector<Vec3>& nodes) {
  const double max_sq = tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, which.size(), 256), 0.0,
      [&](const tbb::blocked_range<size_t>& r, double m) {
        for (size_t s = r.begin(); s != r.end(); ++s) {
          Vec3& x = nodes[which[s]];
          const auto hit = surface.closest(x);
          m = std::max(m, hit.distance_squared);
          x = hit.point;
        }
        return m;
      },
      [](double a, double b) { return std::max(a, b); });
  return std::sqrt(max_sq);
}

Index project_nodes_along(const RaySurfaceIndex& rays, const ClosestPointIndex& surface,
                          const std::vector<Index>& which, const std::vector<Vec3>& towards,
                          std::vector<Vec3>& nodes) {
  if (towards.size() != which.size()) {
    throw InputError("project_nodes_along", "needs one target per node");
  }
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, which.size(), 256), Index{0},
      [&](const tbb::blocked_range<size_t>& r, Index missed) {
        for (size_t s = r.begin(); s != r.end(); ++s) {
          Vec3& x = nodes[which[s]];
          const auto hit = rays.first_hit(x, towards[s]);
          if (hit) {
            x = surface.closest(hit->point, hit->triangle).point;
          } else {
            x = surface.closest(x).point;
            ++missed;
          }
        }
        return missed;
      },
      [](Index a, Index b) { return a + b; });
}

}  // namespace femesh

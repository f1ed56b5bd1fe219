#include "femesh/mesh/project_nodes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>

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

}  // namespace femesh

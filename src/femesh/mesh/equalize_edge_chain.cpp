#include "femesh/mesh/equalize_edge_chain.hpp"

#include <algorithm>

namespace femesh {

void equalize_edge_chain(const ClosestPointIndex& surface, const std::vector<Index>& chain,
                         int passes, std::vector<Vec3>& nodes) {
  const size_t n = chain.size();
  if (n < 3) return;
  std::vector<Vec3> polyline(n);
  std::vector<double> arc(n);
  for (int pass = 0; pass < passes; ++pass) {
    for (size_t s = 0; s < n; ++s) polyline[s] = nodes[chain[s]];
    arc[0] = 0;
    for (size_t s = 1; s < n; ++s) arc[s] = arc[s - 1] + (polyline[s] - polyline[s - 1]).norm();
    const double total = arc.back();
    if (!(total > 0)) return;
    size_t seg = 0;
    for (size_t s = 1; s + 1 < n; ++s) {
      const double target = total * double(s) / double(n - 1);
      while (seg + 2 < n && arc[seg + 1] < target) ++seg;
      const double len = arc[seg + 1] - arc[seg];
      const double t = len > 0 ? std::clamp((target - arc[seg]) / len, 0.0, 1.0) : 0.0;
      nodes[chain[s]] = surface.closest((1 - t) * polyline[seg] + t * polyline[seg + 1]).point;
    }
  }
}

}  // namespace femesh

#include "femesh/mesh/smooth_surface_nodes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "femesh/core/error.hpp"

namespace femesh {

void smooth_surface_nodes(const ClosestPointIndex& surface, const NodeAdjacency& adjacency,
                          const std::vector<Index>& which, const SmoothOptions& options,
                          std::vector<Vec3>& nodes) {
  if (options.iterations < 0) throw InputError("--smooth", "must be >= 0 iterations");
  if (!(options.relax > 0 && options.relax <= 1)) {
    throw InputError("smooth relax", "must be in (0, 1]");
  }
  std::vector<Vec3> moved(which.size());
  for (int it = 0; it < options.iterations; ++it) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, which.size(), 256),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t s = r.begin(); s != r.end(); ++s) {
                          const Index n = which[s];
                          const Index begin = adjacency.offsets[n], end = adjacency.offsets[n + 1];
                          if (begin == end) {
                            moved[s] = nodes[n];
                            continue;
                          }
                          Vec3 mean = Vec3::Zero();
                          for (Index a = begin; a < end; ++a) mean += nodes[adjacency.neighbours[a]];
                          mean /= double(end - begin);
                          const Vec3 target = (1 - options.relax) * nodes[n] + options.relax * mean;
                          moved[s] = surface.closest(target).point;
                        }
                      });
    for (size_t s = 0; s < which.size(); ++s) nodes[which[s]] = moved[s];
  }
}

}  // namespace femesh

#include "femesh/mesh/smooth_surface_nodes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "femesh/core/error.hpp"

namespace femesh {

void smooth_surface_nodes(const SurfaceConstraint& surface, const NodeAdjacency& adjacency,
                          const std::vector<Index>& which, const SmoothOptions& options,
                          std::vector<Vec3>& nodes) {
  if (options.iterations < 0) throw InputError("--smooth", "must be >= 0 iterations");
  if (!(options.relax > 0 && options.relax <= 1)) {
    throw InputError("smooth relax", "must be in (0, 1]");
  }
  std::vector<Vec3> moved(which.size());
  // The triangle under each node, kept from its last projection, gives the
  // tangent plane without a second closest-point query.
  std::vector<Index> triangle(which.size());
  tbb::parallel_for(size_t{0}, which.size(), [&](size_t s) {
    const auto hit = surface.index.closest(nodes[which[s]]);
    nodes[which[s]] = hit.point;
    triangle[s] = hit.triangle;
  });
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
                          for (Index a = begin; a < end; ++a)
                            mean += nodes[adjacency.neighbours[a]];
                          mean /= double(end - begin);
                          Vec3 move = options.relax * (mean - nodes[n]);
                          const Vec3 normal = surface.triangle_normal(triangle[s]);
                          move -= move.dot(normal) * normal;
                          const auto hit = surface.index.closest(nodes[n] + move, triangle[s]);
                          moved[s] = hit.point;
                          triangle[s] = hit.triangle;
                        }
                      });
    for (size_t s = 0; s < which.size(); ++s) nodes[which[s]] = moved[s];
  }
}

}  // namespace femesh

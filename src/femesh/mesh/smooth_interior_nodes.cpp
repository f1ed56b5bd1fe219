#include "femesh/mesh/smooth_interior_nodes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "femesh/core/error.hpp"

namespace femesh {

void smooth_interior_nodes(const BlockGrid& g, int iterations, std::vector<Vec3>& nodes) {
  if (iterations < 0) throw InputError("--interior-smooth", "must be >= 0 iterations");
  if (iterations == 0 || g.div[0] < 2 || g.div[1] < 2 || g.div[2] < 2) return;
  std::vector<Vec3> next = nodes;
  const Index di = 1, dj = g.ni(), dk = g.ni() * g.nj();
  for (int it = 0; it < iterations; ++it) {
    tbb::parallel_for(tbb::blocked_range<Index>(1, g.div[2]),
                      [&](const tbb::blocked_range<Index>& r) {
                        for (Index k = r.begin(); k != r.end(); ++k) {
                          for (Index j = 1; j < g.div[1]; ++j) {
                            for (Index i = 1; i < g.div[0]; ++i) {
                              const Index n = g.node(i, j, k);
                              next[n] = (nodes[n - di] + nodes[n + di] + nodes[n - dj] +
                                         nodes[n + dj] + nodes[n - dk] + nodes[n + dk]) /
                                        6.0;
                            }
                          }
                        }
                      });
    nodes.swap(next);  // boundary nodes are equal in both buffers
  }
}

void smooth_interior_nodes(const NodeAdjacency& adjacency, const std::vector<Index>& which,
                           int iterations, std::vector<Vec3>& nodes) {
  if (iterations < 0) throw InputError("--interior-smooth", "must be >= 0 iterations");
  std::vector<Vec3> next = nodes;
  for (int it = 0; it < iterations; ++it) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, which.size(), 1024),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t s = r.begin(); s != r.end(); ++s) {
                          const Index n = which[s];
                          const Index begin = adjacency.offsets[n], end = adjacency.offsets[n + 1];
                          if (begin == end) continue;
                          Vec3 mean = Vec3::Zero();
                          for (Index a = begin; a < end; ++a)
                            mean += nodes[adjacency.neighbours[a]];
                          next[n] = mean / double(end - begin);
                        }
                      });
    nodes.swap(next);  // nodes outside `which` are equal in both buffers
  }
}

}  // namespace femesh

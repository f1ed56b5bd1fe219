#include "femesh/mesh/smooth_surface_nodes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "femesh/core/error.hpp"

namespace femesh {

SmoothReport smooth_surface_nodes(const SurfaceConstraint& surface, const NodeAdjacency& adjacency,
                                  const std::vector<Index>& which, const SmoothOptions& options,
                                  std::vector<Vec3>& nodes) {
  if (options.iterations < 0) throw InputError("--smooth", "must be >= 0 iterations");
  if (!(options.relax > 0 && options.relax < 2)) {
    throw InputError("smooth relax", "must be in (0, 2)");
  }
  if (options.project_every < 1) throw InputError("smooth project_every", "must be >= 1");
  SmoothReport report;
  // The triangle under each node, kept from its last projection, gives the
  // tangent plane without a second closest-point query.
  std::vector<Index> triangle(which.size());
  tbb::parallel_for(size_t{0}, which.size(), [&](size_t s) {
    const auto hit = surface.index.closest(nodes[which[s]]);
    nodes[which[s]] = hit.point;
    triangle[s] = hit.triangle;
  });
  if (options.iterations == 0 || which.empty()) return report;
  double edge_sum = 0;
  Index edge_count = 0;
  for (Index n : which) {
    for (Index a = adjacency.offsets[n]; a < adjacency.offsets[n + 1]; ++a) {
      edge_sum += (nodes[adjacency.neighbours[a]] - nodes[n]).norm();
      ++edge_count;
    }
  }
  const double tolerance = options.tolerance * (edge_count ? edge_sum / edge_count : 1.0);
  const auto classes = colour_classes(adjacency, which);
  std::vector<double> move2(which.size(), 0.0);
  for (int it = 0; it < options.iterations; ++it) {
    // Between projections nodes slide in their last tangent plane: the drift
    // off the surface is second order in the (small) moves, and closest-point
    // queries are most of the cost. The last iteration always projects.
    const bool project = (it + 1) % options.project_every == 0 || it + 1 == options.iterations;
    // Gauss-Seidel by colour: the nodes of one colour are not neighbours, so
    // they move in parallel, each from its neighbours' newest positions.
    for (const std::vector<size_t>& cls : classes) {
      tbb::parallel_for(
          tbb::blocked_range<size_t>(0, cls.size(), 256), [&](const tbb::blocked_range<size_t>& r) {
            for (size_t q = r.begin(); q != r.end(); ++q) {
              const size_t s = cls[q];
              const Index n = which[s];
              const Index begin = adjacency.offsets[n], end = adjacency.offsets[n + 1];
              if (begin == end) continue;
              Vec3 mean = Vec3::Zero();
              for (Index a = begin; a < end; ++a) mean += nodes[adjacency.neighbours[a]];
              mean /= double(end - begin);
              Vec3 move = options.relax * (mean - nodes[n]);
              const Vec3 normal = surface.triangle_normal(triangle[s]);
              move -= move.dot(normal) * normal;
              if (project) {
                const auto hit = surface.index.closest(nodes[n] + move, triangle[s]);
                move2[s] = (hit.point - nodes[n]).squaredNorm();
                nodes[n] = hit.point;
                triangle[s] = hit.triangle;
              } else {
                move2[s] = move.squaredNorm();
                nodes[n] += move;
              }
            }
          });
    }
    report.iterations = it + 1;
    double sum = 0;
    for (double m : move2) sum += m;
    report.rms_move = std::sqrt(sum / double(which.size()));
    if (report.rms_move < tolerance && project) break;
  }
  return report;
}

}  // namespace femesh

#include "femesh/mesh/improve_surface_quads.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>

#include "femesh/core/error.hpp"
#include "femesh/mesh/node_adjacency.hpp"
#include "femesh/mesh/node_hex_incidence.hpp"

namespace femesh {
namespace {

using Quads = std::vector<std::array<Index, 4>>;

// The sine of corner k of quad q in the quad's own plane (its diagonals'
// normal), negative where that plane is turned over against the surface's
// normal at the node (a quad folded over on the surface) or at a reflex
// corner; -1 at a collapsed edge.
double corner_sine(const Quads& quads, Index q, int k, const std::vector<Vec3>& nodes,
                   const std::vector<Vec3>& normal) {
  const auto& c = quads[q];
  const Vec3& x = nodes[c[k]];
  const Vec3 a = nodes[c[(k + 1) % 4]] - x, b = nodes[c[(k + 3) % 4]] - x;
  Vec3 plane = (nodes[c[2]] - nodes[c[0]]).cross(nodes[c[3]] - nodes[c[1]]);
  const double ab = a.norm() * b.norm(), p = plane.norm();
  if (!(ab > 0 && p > 0)) return -1.0;
  if (plane.dot(normal[c[k]]) < 0) plane = -plane;
  return a.cross(b).dot(plane) / (ab * p);
}

}  // namespace

SurfaceQuadReport improve_surface_quads(const SurfaceConstraint& surface, const Quads& quads,
                                        const std::vector<Index>& which,
                                        const SurfaceQuadOptions& options,
                                        std::vector<Vec3>& nodes) {
  if (options.sweeps < 0) throw InputError("surface quad sweeps", "must be >= 0");
  SurfaceQuadReport report;
  const Index num_nodes = static_cast<Index>(nodes.size());
  const NodeHexIncidence nq = node_cell_incidence(num_nodes, quads);

  // Each quad node's normal: the surface's under it, turned to agree with the
  // quads around it (whose winding is outwards even where the surface's
  // triangles are not).
  std::vector<Vec3> normal(nodes.size(), Vec3::Zero());
  std::vector<Index> triangle(nodes.size(), -1);
  auto update_normals = [&] {
    tbb::parallel_for(Index{0}, num_nodes, [&](Index n) {
      if (nq.offsets[n] == nq.offsets[n + 1]) return;
      Vec3 around = Vec3::Zero();
      for (Index u = nq.offsets[n]; u < nq.offsets[n + 1]; ++u) {
        const auto& c = quads[nq.slots[u] / 4];
        around += (nodes[c[2]] - nodes[c[0]]).cross(nodes[c[3]] - nodes[c[1]]);
      }
      const auto hit = surface.index.closest(nodes[n], triangle[n]);
      triangle[n] = hit.triangle;
      Vec3 t = surface.triangle_normal(hit.triangle);
      if (t.isZero()) t = around.normalized();
      normal[n] = t.dot(around) < 0 ? Vec3(-t) : t;
    });
  };

  // The worst corner that node n's position changes: its own corner and its
  // two neighbours' in each of its quads.
  auto worst_at = [&](Index n) {
    double w = std::numeric_limits<double>::infinity();
    for (Index u = nq.offsets[n]; u < nq.offsets[n + 1]; ++u) {
      const Index q = nq.slots[u] / 4;
      const int k = nq.slots[u] % 4;
      for (int d : {0, 1, 3}) w = std::min(w, corner_sine(quads, q, (k + d) % 4, nodes, normal));
    }
    return w;
  };
  auto worst_of_all = [&] {
    std::vector<char> seen(quads.size(), 0);
    double w = 1.0;
    for (Index n : which)
      for (Index u = nq.offsets[n]; u < nq.offsets[n + 1]; ++u) {
        const Index q = nq.slots[u] / 4;
        if (seen[q]) continue;
        seen[q] = 1;
        for (int k = 0; k < 4; ++k) w = std::min(w, corner_sine(quads, q, k, nodes, normal));
      }
    return w;
  };

  update_normals();
  report.min_before = report.min_after = worst_of_all();
  if (options.sweeps == 0 || which.empty()) return report;

  const NodeAdjacency sharing = quad_node_adjacency(num_nodes, quads);
  const auto classes = colour_classes(sharing, which);
  constexpr double kSteps[] = {0.25, 1.0 / 16, 1.0 / 64};
  constexpr int kRepeats = 4;  // moves per step size before it shrinks
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    if (sweep > 0) update_normals();
    std::atomic<Index> moves{0};
    for (const std::vector<size_t>& cls : classes) {
      tbb::parallel_for(
          tbb::blocked_range<size_t>(0, cls.size(), 64), [&](const tbb::blocked_range<size_t>& r) {
            std::vector<Vec3> dirs;
            for (size_t i = r.begin(); i != r.end(); ++i) {
              const Index n = which[cls[i]];
              if (nq.offsets[n] == nq.offsets[n + 1]) continue;
              double current = worst_at(n);
              if (!(current < options.search_below)) continue;
              // The tangent plane's directions: 8 around, and towards each
              // neighbour along a quad edge; steps of the mean edge.
              const Vec3 nn = normal[n];
              const Vec3 t1 = nn.unitOrthogonal(), t2 = nn.cross(t1);
              dirs.clear();
              for (int a = 0; a < 8; ++a) {
                const double phi = a * M_PI / 4;
                dirs.push_back(std::cos(phi) * t1 + std::sin(phi) * t2);
              }
              double edge = 0;
              int edges = 0;
              for (Index u = nq.offsets[n]; u < nq.offsets[n + 1]; ++u) {
                const Index q = nq.slots[u] / 4;
                const int k = nq.slots[u] % 4;
                for (int d : {1, 3}) {
                  Vec3 e = nodes[quads[q][(k + d) % 4]] - nodes[n];
                  edge += e.norm();
                  ++edges;
                  e -= e.dot(nn) * nn;
                  if (e.norm() > 0) dirs.push_back(e.normalized());
                }
              }
              edge /= edges;
              Vec3 at = nodes[n];
              Index at_triangle = triangle[n];
              bool moved = false;
              for (double step : kSteps) {
                for (int rep = 0; rep < kRepeats; ++rep) {
                  double best = current;
                  Vec3 best_x = at;
                  Index best_t = at_triangle;
                  for (const Vec3& d : dirs) {
                    const auto hit = surface.index.closest(at + step * edge * d, at_triangle);
                    nodes[n] = hit.point;
                    const double w = worst_at(n);
                    if (w > best + 1e-12) {
                      best = w;
                      best_x = hit.point;
                      best_t = hit.triangle;
                    }
                  }
                  nodes[n] = at;
                  if (best_x == at) break;
                  at = best_x;
                  at_triangle = best_t;
                  current = best;
                  nodes[n] = at;
                  moved = true;
                }
              }
              triangle[n] = at_triangle;
              if (moved) moves.fetch_add(1, std::memory_order_relaxed);
            }
          });
    }
    report.sweeps = sweep + 1;
    report.moves += moves.load();
    if (moves.load() == 0) break;
  }
  update_normals();
  report.min_after = worst_of_all();
  return report;
}

}  // namespace femesh

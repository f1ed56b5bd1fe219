// Mid-edge nodes of 20-node hexes, on the surface where valid; see quadratic_hexes.hpp.
#include "femesh/mesh/quadratic_hexes.hpp"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include "femesh/core/element_faces.hpp"

namespace femesh {
namespace {

constexpr int kNumPoints = 35;  // 27 Gauss points (3x3x3) and 8 corners

// Natural coordinates of the 20 nodes: the 8 corners, then the mid-edges.
std::array<Vec3, 20> natural_nodes() {
  std::array<Vec3, 20> r;
  const int sign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                          {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  for (int a = 0; a < 8; ++a) r[a] = Vec3(sign[a][0], sign[a][1], sign[a][2]);
  for (int e = 0; e < 12; ++e) {
    r[8 + e] = 0.5 * (r[kHexEdgeCorners[e][0]] + r[kHexEdgeCorners[e][1]]);
  }
  return r;
}

// dN_a/d(xi, eta, zeta) of the serendipity shape functions at natural point p:
//   corner a:   N = (1+xi xi_a)(1+eta eta_a)(1+zeta zeta_a)(xi xi_a+eta eta_a+zeta zeta_a-2)/8
//   mid-edge a (coordinate k of r_a is 0): N = (1-p_k^2) prod_{j != k} (1+p_j r_aj) / 4
std::array<Vec3, 20> shape_gradients(const Vec3& p) {
  static const std::array<Vec3, 20> r = natural_nodes();
  std::array<Vec3, 20> g;
  for (int a = 0; a < 8; ++a) {
    const Vec3 f = Vec3::Ones() + p.cwiseProduct(r[a]);  // 1 + p_j r_aj
    const double s = p.dot(r[a]);
    for (int d = 0; d < 3; ++d) {
      const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
      g[a][d] = 0.125 * r[a][d] * f[d1] * f[d2] * (s - 2 + f[d]);
    }
  }
  for (int a = 8; a < 20; ++a) {
    int k = 0;
    while (r[a][k] != 0) ++k;
    const Vec3 f = Vec3::Ones() + p.cwiseProduct(r[a]);
    const double q = 1 - p[k] * p[k];
    for (int d = 0; d < 3; ++d) {
      const int d1 = (d + 1) % 3, d2 = (d + 2) % 3;
      g[a][d] =
          d == k ? -0.5 * p[k] * f[d1] * f[d2] : 0.25 * q * r[a][d] * (d1 == k ? f[d2] : f[d1]);
    }
  }
  return g;
}

using GradientTable = std::array<std::array<Vec3, 20>, kNumPoints>;

const GradientTable& gradient_table() {
  static const GradientTable table = [] {
    GradientTable t;
    const double gp[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
    int n = 0;
    for (double z : gp)
      for (double y : gp)
        for (double x : gp) t[n++] = shape_gradients(Vec3(x, y, z));
    const std::array<Vec3, 20> r = natural_nodes();
    for (int a = 0; a < 8; ++a) t[n++] = shape_gradients(r[a]);
    return t;
  }();
  return table;
}

struct EdgeKey {
  std::uint64_t nodes;  // min << 32 | max
  std::uint32_t slot;   // 12 * hex + local edge
};

// Unique edges of the mesh; fills out.hex_edges, returns each edge's two corners.
std::vector<std::array<Index, 2>> number_edges(const HexMesh& mesh, QuadraticHexes& out) {
  const size_t num_hexes = mesh.hexes.size();
  std::vector<EdgeKey> keys(12 * num_hexes);
  tbb::parallel_for(size_t{0}, num_hexes, [&](size_t h) {
    for (int e = 0; e < 12; ++e) {
      const auto a = static_cast<std::uint32_t>(mesh.hexes[h][kHexEdgeCorners[e][0]]);
      const auto b = static_cast<std::uint32_t>(mesh.hexes[h][kHexEdgeCorners[e][1]]);
      keys[12 * h + e] = {(std::uint64_t{std::min(a, b)} << 32) | std::max(a, b),
                          static_cast<std::uint32_t>(12 * h + e)};
    }
  });
  tbb::parallel_sort(keys.begin(), keys.end(), [](const EdgeKey& x, const EdgeKey& y) {
    return x.nodes != y.nodes ? x.nodes < y.nodes : x.slot < y.slot;
  });
  out.hex_edges.resize(num_hexes);
  std::vector<std::array<Index, 2>> ends;
  for (size_t i = 0; i < keys.size(); ++i) {
    if (i == 0 || keys[i].nodes != keys[i - 1].nodes) {
      ends.push_back({static_cast<Index>(keys[i].nodes >> 32),
                      static_cast<Index>(keys[i].nodes & 0xffffffffu)});
    }
    out.hex_edges[keys[i].slot / 12][keys[i].slot % 12] = static_cast<Index>(ends.size() - 1);
  }
  return ends;
}

}  // namespace

double min_quadratic_hex_jacobian(const std::array<Vec3, 20>& x) {
  const GradientTable& table = gradient_table();
  double min_det = std::numeric_limits<double>::infinity();
  for (const std::array<Vec3, 20>& g : table) {
    Mat3 j = Mat3::Zero();
    for (int a = 0; a < 20; ++a) j += x[a] * g[a].transpose();
    min_det = std::min(min_det, j.determinant());
  }
  return min_det;
}

QuadraticHexes quadratic_hexes(const HexMesh& mesh, const SurfaceConstraint* surface,
                               const QuadraticHexOptions& options) {
  QuadraticHexes out;
  const std::vector<std::array<Index, 2>> ends = number_edges(mesh, out);
  const size_t num_edges = ends.size(), num_hexes = mesh.hexes.size();
  std::vector<Vec3> mid(num_edges);
  tbb::parallel_for(size_t{0}, num_edges, [&](size_t e) {
    mid[e] = 0.5 * (mesh.nodes[ends[e][0]] + mesh.nodes[ends[e][1]]);
  });

  // Boundary edges with both ends on the surface get a projected target.
  std::vector<double> t(num_edges, 0.0);  // fraction of the move to the surface
  std::vector<Vec3> target;
  std::vector<std::uint8_t> on_surface(num_edges, 0);
  const bool project = surface != nullptr && mesh.node_on_surface.size() == mesh.nodes.size();
  if (project) {
    for (const ElementFace& f : boundary_element_faces(mesh.hexes)) {
      for (int i = 0; i < 4; ++i) {
        const Index e = out.hex_edges[f.element][kFaceMidEdges[f.face][i] - 8];
        if (mesh.node_on_surface[ends[e][0]] != 0 && mesh.node_on_surface[ends[e][1]] != 0) {
          t[e] = 1.0;
        }
      }
    }
    for (size_t e = 0; e < num_edges; ++e) on_surface[e] = t[e] > 0 ? 1 : 0;
    target = mid;
    tbb::parallel_for(size_t{0}, num_edges, [&](size_t e) {
      if (t[e] > 0) target[e] = surface->closest(mid[e]);
    });
    out.num_on_surface = static_cast<Index>(std::count(t.begin(), t.end(), 1.0));
  }

  auto element_nodes = [&](size_t h, double s, std::array<Vec3, 20>& x) {
    for (int a = 0; a < 8; ++a) x[a] = mesh.nodes[mesh.hexes[h][a]];
    for (int i = 0; i < 12; ++i) {
      const Index e = out.hex_edges[h][i];
      x[8 + i] = t[e] > 0 ? Vec3(mid[e] + s * t[e] * (target[e] - mid[e])) : mid[e];
    }
  };
  auto projected = [&](size_t h) {
    return std::any_of(out.hex_edges[h].begin(), out.hex_edges[h].end(),
                       [&](Index e) { return t[e] > 0; });
  };

  if (project) {
    // scale[h] < 1: the fraction of its nodes' current moves element h keeps.
    std::vector<double> scale(num_hexes, 1.0);
    for (int round = 0; round <= options.max_rounds; ++round) {
      tbb::parallel_for(size_t{0}, num_hexes, [&](size_t h) {
        scale[h] = 1.0;
        if (!projected(h)) return;
        std::array<Vec3, 20> x;
        element_nodes(h, 1.0, x);
        if (min_quadratic_hex_jacobian(x) > 0) return;
        double lo = 0.0, hi = 1.0;  // lo valid (or 0), hi not
        if (round < options.max_rounds) {
          for (int i = 0; i < options.bisection_steps; ++i) {
            const double s = 0.5 * (lo + hi);
            element_nodes(h, s, x);
            (min_quadratic_hex_jacobian(x) > 0 ? lo : hi) = s;
          }
        }
        scale[h] = lo;
      });
      // A node shared by several offending elements keeps the smallest fraction.
      std::vector<double> next = t;
      bool changed = false;
      for (size_t h = 0; h < num_hexes; ++h) {
        if (scale[h] >= 1.0) continue;
        changed = true;
        for (Index e : out.hex_edges[h]) next[e] = std::min(next[e], scale[h] * t[e]);
      }
      t.swap(next);
      if (!changed) break;
    }
    for (size_t e = 0; e < num_edges; ++e) {
      if (on_surface[e] != 0 && t[e] < 1.0) ++out.num_pulled_back;
    }
  }

  out.edge_nodes.resize(num_edges);
  tbb::parallel_for(size_t{0}, num_edges, [&](size_t e) {
    out.edge_nodes[e] = t[e] > 0 ? Vec3(mid[e] + t[e] * (target[e] - mid[e])) : mid[e];
  });
  std::vector<std::uint8_t> invalid(num_hexes, 0);
  tbb::parallel_for(size_t{0}, num_hexes, [&](size_t h) {
    std::array<Vec3, 20> x;
    element_nodes(h, 1.0, x);
    invalid[h] = min_quadratic_hex_jacobian(x) > 0 ? 0 : 1;
  });
  out.num_invalid = static_cast<Index>(std::count(invalid.begin(), invalid.end(), 1));
  return out;
}

}  // namespace femesh

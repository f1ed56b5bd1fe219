// See layer_thickness.hpp.
#include "femesh/mesh/layer_thickness.hpp"

#include <algorithm>
#include <limits>

#include "femesh/core/error.hpp"
#include "femesh/core/hex_convention.hpp"
#include "femesh/mesh/guarded_smoothing.hpp"
#include "femesh/mesh/node_hex_incidence.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"

namespace femesh {
namespace {

struct HexGuard {
  bool valid = false;
  double scaled_jacobian = -1;
};

HexGuard guard_of(const std::vector<Vec3>& x, const Hex& h) {
  HexCorners c;
  for (int k = 0; k < 8; ++k) c[k] = x[h[k]];
  return {min_jacobian_bound(c) > 0, hex_scaled_jacobian(x, h)};
}

// The worst hex at node n: whether all are valid, and the lowest scaled Jacobian.
HexGuard worst_at(const HexMesh& mesh, const NodeHexIncidence& inc, Index n) {
  HexGuard worst{true, std::numeric_limits<double>::infinity()};
  for (Index a = inc.offsets[n]; a < inc.offsets[n + 1]; ++a) {
    const HexGuard g = guard_of(mesh.nodes, mesh.hexes[inc.slots[a] / 8]);
    worst.valid = worst.valid && g.valid;
    worst.scaled_jacobian = std::min(worst.scaled_jacobian, g.scaled_jacobian);
  }
  return worst;
}

// The shortest of the edges at node n but the one to node `except`.
double shortest_edge_at(const HexMesh& mesh, const NodeHexIncidence& inc, Index n, Index except) {
  double shortest = std::numeric_limits<double>::infinity();
  for (Index a = inc.offsets[n]; a < inc.offsets[n + 1]; ++a) {
    const Hex& h = mesh.hexes[inc.slots[a] / 8];
    for (int e : hex::kCornerFrames[inc.slots[a] % 8])
      if (h[e] != except) shortest = std::min(shortest, (mesh.nodes[h[e]] - mesh.nodes[n]).norm());
  }
  return shortest;
}

}  // namespace

EdgeLengthBounds layer_edge_bounds(const HexMesh& mesh, const BoundaryLayer& layer,
                                   const LayerThicknessOptions& options) {
  EdgeLengthBounds bounds;
  const size_t B = layer.outer_nodes.size();
  const size_t Q = layer.base_hex.size();
  if (layer.thickness.size() != B || layer.first_copy + static_cast<Index>(B) > mesh.num_nodes() ||
      layer.first_hex + static_cast<Index>(Q) > mesh.num_hexes())
    throw InputError("boundary layer", "its copies, hexes or thicknesses do not fit the mesh");
  if (options.min_fraction > 0) {
    for (size_t k = 0; k < B; ++k) {
      bounds.edges.push_back({layer.first_copy + static_cast<Index>(k), layer.outer_nodes[k]});
      bounds.min_length.push_back(options.min_fraction * layer.thickness[k]);
    }
  }
  if (options.keep_edge_fraction > 0) {
    // Corners 0-3 of a layer hex are the copies, 4-7 the surface face;
    // each edge once (neighbouring layer hexes share it).
    std::vector<std::array<Index, 2>> edges;
    edges.reserve(8 * Q);
    for (size_t q = 0; q < Q; ++q) {
      const Hex& h = mesh.hexes[layer.first_hex + static_cast<Index>(q)];
      for (int face : {0, 4})
        for (int c = 0; c < 4; ++c) {
          const Index a = h[face + c], b = h[face + (c + 1) % 4];
          edges.push_back({std::min(a, b), std::max(a, b)});
        }
    }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (const auto& e : edges) {
      bounds.edges.push_back(e);
      bounds.min_length.push_back(options.keep_edge_fraction *
                                  (mesh.nodes[e[0]] - mesh.nodes[e[1]]).norm());
    }
  }
  return bounds;
}

LayerThicknessReport restore_layer_thickness(HexMesh& mesh, const BoundaryLayer& layer,
                                             const LayerThicknessOptions& options) {
  const size_t B = layer.outer_nodes.size();
  if (layer.thickness.size() != B || layer.first_copy + static_cast<Index>(B) > mesh.num_nodes())
    throw InputError("boundary layer", "its copies or thicknesses do not fit the mesh");
  auto ratio = [&](size_t k) {
    const double t = (mesh.nodes[layer.first_copy + k] - mesh.nodes[layer.outer_nodes[k]]).norm();
    return layer.thickness[k] > 0 ? t / layer.thickness[k]
                                  : std::numeric_limits<double>::infinity();
  };
  LayerThicknessReport r;
  std::vector<Index> thin;
  r.min_ratio_before = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < B; ++k) {
    const double q = ratio(k);
    r.min_ratio_before = std::min(r.min_ratio_before, q);
    if (q < options.min_fraction) thin.push_back(static_cast<Index>(k));
  }
  r.thin_before = static_cast<Index>(thin.size());
  r.min_ratio_after = r.min_ratio_before;
  if (thin.empty() || options.min_fraction <= 0) {
    r.thin_after = r.thin_before;
    return r;
  }
  const NodeHexIncidence inc = node_hex_incidence(mesh.num_nodes(), mesh.hexes);
  const double floor = mesh_min_scaled_jacobian(mesh);
  for (int sweep = 0; sweep < options.sweeps && !thin.empty(); ++sweep) {
    Index moved = 0;
    std::vector<Index> still;
    for (Index k : thin) {
      const Index copy = layer.first_copy + k, outer = layer.outer_nodes[k];
      const Vec3 start = mesh.nodes[copy];
      const Vec3 edge = start - mesh.nodes[outer];
      const double length = edge.norm();
      if (!(length > 0)) {
        still.push_back(k);
        continue;
      }
      const Vec3 target = mesh.nodes[outer] + edge * (layer.thickness[k] / length);
      const HexGuard now = worst_at(mesh, inc, copy);
      const double lowest = std::min(floor, now.scaled_jacobian);
      // Pushing the copy inward shortens its edges into the interior: none
      // may end shorter than the layer's minimum (or than it is, if shorter).
      const double min_edge = std::min(options.min_fraction * layer.thickness[k],
                                       shortest_edge_at(mesh, inc, copy, outer));
      bool kept = false;
      for (double step : {1.0, 0.5, 0.25}) {
        mesh.nodes[copy] = start + step * (target - start);
        const HexGuard g = worst_at(mesh, inc, copy);
        if (g.valid && g.scaled_jacobian >= lowest &&
            shortest_edge_at(mesh, inc, copy, outer) >= min_edge) {
          kept = true;
          break;
        }
      }
      if (!kept) mesh.nodes[copy] = start;
      moved += kept;
      if (ratio(k) < options.min_fraction) still.push_back(k);
    }
    r.moves += moved;
    thin = std::move(still);
    if (moved == 0) break;
  }
  r.thin_after = static_cast<Index>(thin.size());
  r.min_ratio_after = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < B; ++k) r.min_ratio_after = std::min(r.min_ratio_after, ratio(k));
  return r;
}

}  // namespace femesh

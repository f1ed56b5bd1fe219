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
  const Index first_copy = layer.first_copy, end_copy = first_copy + static_cast<Index>(B);
  // The nodes that may follow a copy: its edge neighbours into the interior
  // (neither on the surface nor copies; its own surface node is the one
  // boundary node it shares an edge with, on the surface or not).
  auto behind_of = [&](Index copy, Index outer, std::vector<Index>& behind) {
    behind.clear();
    for (Index a = inc.offsets[copy]; a < inc.offsets[copy + 1]; ++a) {
      const Hex& h = mesh.hexes[inc.slots[a] / 8];
      for (int e : hex::kCornerFrames[inc.slots[a] % 8]) {
        const Index b = h[e];
        if (b == outer || mesh.node_on_surface[b] != 0 || (b >= first_copy && b < end_copy))
          continue;
        if (std::find(behind.begin(), behind.end(), b) == behind.end()) behind.push_back(b);
      }
    }
  };
  // Per copy: the surface's inward normal at its node (the layer hexes'
  // surface faces, corners 4-7, area-weighted), the other way back where the
  // copy has slid sideways and its own edge no longer points inward.
  std::vector<Vec3> inward(B, Vec3::Zero());
  for (Index q = layer.first_hex; q < layer.first_hex + static_cast<Index>(layer.base_hex.size());
       ++q) {
    const Hex& h = mesh.hexes[q];
    const Vec3 area =
        (mesh.nodes[h[6]] - mesh.nodes[h[4]]).cross(mesh.nodes[h[7]] - mesh.nodes[h[5]]);
    for (int c = 0; c < 4; ++c)
      if (h[c] >= first_copy && h[c] < end_copy) inward[h[c] - first_copy] -= area;
  }
  for (Vec3& v : inward)
    if (v.norm() > 0) v.normalize();
  const double floor = mesh_min_scaled_jacobian(mesh);
  std::vector<Index> behind, moved_nodes;
  std::vector<Vec3> behind_start;
  for (int sweep = 0; sweep < options.sweeps && !thin.empty(); ++sweep) {
    Index moved = 0;
    std::vector<Index> still;
    for (Index k : thin) {
      const Index copy = first_copy + k, outer = layer.outer_nodes[k];
      const Vec3 start = mesh.nodes[copy];
      const Vec3 edge = start - mesh.nodes[outer];
      const double length = edge.norm();
      if (!(length > 0)) {
        still.push_back(k);
        continue;
      }
      // Back along its edge, along the surface's inward normal, or between.
      const Vec3 along = edge / length;
      Vec3 mid = along + inward[k];
      if (mid.norm() > 0) mid.normalize();
      const std::array<Vec3, 3> targets = {
          mesh.nodes[outer] + layer.thickness[k] * along,
          mesh.nodes[outer] + layer.thickness[k] * (inward[k].norm() > 0 ? inward[k] : along),
          mesh.nodes[outer] + layer.thickness[k] * (mid.norm() > 0 ? mid : along)};
      behind_of(copy, outer, behind);
      behind_start.clear();
      for (Index b : behind) behind_start.push_back(mesh.nodes[b]);
      // The worst hex now at the nodes a trial may move, and their shortest
      // edges: a trial may not go below either (nor below the floor).
      moved_nodes.assign(1, copy);
      moved_nodes.insert(moved_nodes.end(), behind.begin(), behind.end());
      double lowest = options.keep_local_worst ? std::numeric_limits<double>::infinity() : floor,
             min_edge = options.min_fraction * layer.thickness[k];
      for (Index n : moved_nodes) {
        lowest = std::min(lowest, worst_at(mesh, inc, n).scaled_jacobian);
        min_edge = std::min(min_edge, shortest_edge_at(mesh, inc, n, n == copy ? outer : n));
      }
      // The worst scaled Jacobian at the first `count` moved nodes, or -inf
      // where the trial breaks a rule.
      constexpr double kRefused = -std::numeric_limits<double>::infinity();
      auto trial = [&](size_t count) {
        double worst = std::numeric_limits<double>::infinity();
        for (size_t i = 0; i < count; ++i) {
          const Index n = moved_nodes[i];
          const HexGuard g = worst_at(mesh, inc, n);
          if (!g.valid || g.scaled_jacobian < lowest) return kRefused;
          if (shortest_edge_at(mesh, inc, n, n == copy ? outer : n) < min_edge) return kRefused;
          worst = std::min(worst, g.scaled_jacobian);
        }
        return worst;
      };
      auto place = [&](const Vec3& move, double follow) {
        mesh.nodes[copy] = start + move;
        for (size_t i = 0; i < behind.size(); ++i)
          mesh.nodes[behind[i]] = behind_start[i] + (follow * options.behind_follows) * move;
      };
      // The longest step some direction admits; of its directions, the one
      // with the best worst hex. Per direction the copy alone first, then
      // with the nodes behind following half or all of its move (where the
      // copy alone would crowd them).
      bool kept = false;
      for (double step : {1.0, 0.5, 0.25}) {
        double best = kRefused, best_follow = 0;
        Vec3 best_move = Vec3::Zero();
        for (const Vec3& target : targets) {
          const Vec3 move = step * (target - start);
          for (double follow : {0.0, 0.5, 1.0}) {
            if (follow > 0 && (behind.empty() || options.behind_follows <= 0)) break;
            place(move, follow);
            const double worst = trial(follow > 0 ? moved_nodes.size() : 1);
            if (worst == kRefused) continue;
            if (worst > best) {
              best = worst;
              best_move = move;
              best_follow = follow;
            }
            break;
          }
        }
        if (best != kRefused) {
          place(best_move, best_follow);
          kept = true;
          break;
        }
      }
      if (!kept) place(Vec3::Zero(), 0);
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

// Edge-length figures of a hex mesh, computed directly from the nodes (no
// metric library), for the boundary layer's targets: the shortest edge
// against the median edge, and the edge ratio (longest over shortest of the
// 12 edges) of the hexes with a node on the surface. Cost O(#H log #H).
#pragma once

#include <algorithm>
#include <array>
#include <limits>
#include <utility>
#include <vector>

#include "femesh/core/hex_convention.hpp"
#include "femesh/core/hex_mesh.hpp"

namespace femesh::test {

struct EdgeFigures {
  double shortest = 0;  // over every edge of the mesh
  double median = 0;    // of the distinct edges
  // Over the hexes with a node on the surface (node_on_surface): the largest
  // and the 99th percentile of longest / shortest edge.
  double boundary_max_edge_ratio = 0;
  double boundary_p99_edge_ratio = 0;
};

inline EdgeFigures edge_figures(const HexMesh& mesh) {
  std::vector<std::pair<Index, Index>> edges;
  edges.reserve(mesh.hexes.size() * 12);
  std::vector<double> ratios;
  for (const Hex& h : mesh.hexes) {
    double lo = std::numeric_limits<double>::infinity(), hi = 0;
    bool on_surface = false;
    for (const auto& e : hex::kEdges) {
      const Index a = h[e[0]], b = h[e[1]];
      edges.emplace_back(std::min(a, b), std::max(a, b));
      const double l = (mesh.nodes[a] - mesh.nodes[b]).norm();
      lo = std::min(lo, l);
      hi = std::max(hi, l);
    }
    for (Index n : h) on_surface = on_surface || mesh.node_on_surface[n] != 0;
    if (on_surface) ratios.push_back(lo > 0 ? hi / lo : std::numeric_limits<double>::infinity());
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  std::vector<double> lengths(edges.size());
  for (size_t i = 0; i < edges.size(); ++i)
    lengths[i] = (mesh.nodes[edges[i].first] - mesh.nodes[edges[i].second]).norm();
  EdgeFigures f;
  if (lengths.empty()) return f;
  f.shortest = *std::min_element(lengths.begin(), lengths.end());
  std::nth_element(lengths.begin(), lengths.begin() + lengths.size() / 2, lengths.end());
  f.median = lengths[lengths.size() / 2];
  if (!ratios.empty()) {
    std::sort(ratios.begin(), ratios.end());
    f.boundary_max_edge_ratio = ratios.back();
    f.boundary_p99_edge_ratio = ratios[static_cast<size_t>(0.99 * (ratios.size() - 1))];
  }
  return f;
}

}  // namespace femesh::test

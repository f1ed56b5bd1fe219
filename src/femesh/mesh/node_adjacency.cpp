#include "femesh/mesh/node_adjacency.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstddef>

#include "femesh/core/hex_convention.hpp"

namespace femesh {

namespace {

// Compressed rows from the cell edges (a, b) that `for_each_edge` visits, each
// in both directions. Rows are filled by counting (no global sort of the
// #cells x edges pairs, which dominated rebuilds), then sorted and deduplicated
// row by row in parallel: rows hold a few dozen entries at most.
template <class ForEachEdge>
NodeAdjacency adjacency_from_edges(Index num_nodes, ForEachEdge&& for_each_edge) {
  std::vector<Index> count(static_cast<size_t>(num_nodes) + 1, 0);
  for_each_edge([&](Index a, Index b) {
    ++count[a + 1];
    ++count[b + 1];
  });
  for (Index n = 0; n < num_nodes; ++n) count[n + 1] += count[n];
  std::vector<Index> raw(count.back());
  std::vector<Index> fill(count.begin(), count.end() - 1);
  for_each_edge([&](Index a, Index b) {
    raw[fill[a]++] = b;
    raw[fill[b]++] = a;
  });
  // Sort and deduplicate each row in place; `fill[n]` becomes its new length.
  tbb::parallel_for(tbb::blocked_range<Index>(0, num_nodes, 4096),
                    [&](const tbb::blocked_range<Index>& r) {
                      for (Index n = r.begin(); n != r.end(); ++n) {
                        auto* first = raw.data() + count[n];
                        auto* last = raw.data() + count[n + 1];
                        std::sort(first, last);
                        fill[n] = static_cast<Index>(std::unique(first, last) - first);
                      }
                    });
  NodeAdjacency adj;
  adj.offsets.assign(static_cast<size_t>(num_nodes) + 1, 0);
  for (Index n = 0; n < num_nodes; ++n) adj.offsets[n + 1] = adj.offsets[n] + fill[n];
  adj.neighbours.resize(adj.offsets.back());
  tbb::parallel_for(
      tbb::blocked_range<Index>(0, num_nodes, 4096), [&](const tbb::blocked_range<Index>& r) {
        for (Index n = r.begin(); n != r.end(); ++n)
          std::copy_n(raw.data() + count[n], fill[n], adj.neighbours.data() + adj.offsets[n]);
      });
  return adj;
}

}  // namespace

NodeAdjacency quad_edge_adjacency(Index num_nodes, const std::vector<std::array<Index, 4>>& quads) {
  return adjacency_from_edges(num_nodes, [&](auto&& edge) {
    for (const auto& q : quads)
      for (int e = 0; e < 4; ++e) edge(q[e], q[(e + 1) % 4]);
  });
}

NodeAdjacency quad_node_adjacency(Index num_nodes, const std::vector<std::array<Index, 4>>& quads) {
  return adjacency_from_edges(num_nodes, [&](auto&& edge) {
    for (const auto& q : quads)
      for (int a = 0; a < 4; ++a)
        for (int b = a + 1; b < 4; ++b) edge(q[a], q[b]);
  });
}

NodeAdjacency hex_edge_adjacency(Index num_nodes, const std::vector<Hex>& hexes) {
  return adjacency_from_edges(num_nodes, [&](auto&& edge) {
    for (const Hex& h : hexes)
      for (const auto& e : hex::kEdges) edge(h[e[0]], h[e[1]]);
  });
}

std::vector<std::vector<size_t>> colour_classes(const NodeAdjacency& adjacency,
                                                const std::vector<Index>& which) {
  std::vector<int> colour(adjacency.offsets.size() - 1, -1);
  std::vector<std::vector<size_t>> classes;
  std::vector<char> used;
  for (size_t s = 0; s < which.size(); ++s) {
    const Index n = which[s];
    used.assign(classes.size() + 1, 0);
    for (Index a = adjacency.offsets[n]; a < adjacency.offsets[n + 1]; ++a) {
      const int c = colour[adjacency.neighbours[a]];
      if (c >= 0) used[c] = 1;
    }
    const int c = static_cast<int>(std::find(used.begin(), used.end(), 0) - used.begin());
    if (c == static_cast<int>(classes.size())) classes.emplace_back();
    classes[c].push_back(s);
    colour[n] = c;
  }
  return classes;
}

NodeAdjacency hex_node_adjacency(Index num_nodes, const std::vector<Hex>& hexes) {
  return adjacency_from_edges(num_nodes, [&](auto&& edge) {
    for (const Hex& h : hexes)
      for (int a = 0; a < 8; ++a)
        for (int b = a + 1; b < 8; ++b) edge(h[a], h[b]);
  });
}

}  // namespace femesh

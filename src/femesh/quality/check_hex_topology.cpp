// Face and edge structure of a hex mesh by face uses grouped by their smallest node; see
// check_hex_topology.hpp.
#include "femesh/quality/check_hex_topology.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <string>

#include "femesh/core/error.hpp"
#include "femesh/core/hex_convention.hpp"

namespace femesh {
namespace {

void check_node_indices(const HexMesh& mesh) {
  const Index num_nodes = mesh.num_nodes();
  for (size_t h = 0; h < mesh.hexes.size(); ++h) {
    for (Index n : mesh.hexes[h]) {
      if (n < 0 || n >= num_nodes) {
        throw InputError("hex " + std::to_string(h), "node index " + std::to_string(n) +
                                                         " is outside the " +
                                                         std::to_string(num_nodes) + " nodes");
      }
    }
  }
}

// One use of a face by a hex: the face's three larger node indices (its
// smallest is the bucket it is in) and where it comes from (6 * hex + face).
struct FaceUse {
  std::array<Index, 3> rest;
  std::int64_t hex_face;
};

bool operator<(const FaceUse& a, const FaceUse& b) {
  return a.rest != b.rest ? a.rest < b.rest : a.hex_face < b.hex_face;
}

// Every hex's 6 face uses in compressed rows by their smallest node, each
// row sorted: equal faces are adjacent within a row. Linear in #H (a
// counting sort by node, then rows of a dozen uses each) where one sort of
// all 6 #H keys is O(#H log #H) and cache-hostile.
struct FaceUses {
  std::vector<Index> offsets;  // #N + 1
  std::vector<FaceUse> uses;   // 6 #H
};

FaceUses sorted_face_uses(const HexMesh& mesh) {
  check_node_indices(mesh);
  const size_t num_hexes = mesh.hexes.size(), num_nodes = mesh.nodes.size();
  std::vector<std::array<Index, 4>> sorted(6 * num_hexes);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, num_hexes, 4096),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t h = r.begin(); h != r.end(); ++h)
                        for (size_t f = 0; f < 6; ++f) {
                          std::array<Index, 4>& k = sorted[6 * h + f];
                          for (size_t i = 0; i < 4; ++i)
                            k[i] = mesh.hexes[h][static_cast<size_t>(hex::kFaces[f][i])];
                          std::sort(k.begin(), k.end());
                        }
                    });
  FaceUses out;
  out.offsets.assign(num_nodes + 1, 0);
  for (const auto& k : sorted) ++out.offsets[k[0] + 1];
  for (size_t n = 0; n < num_nodes; ++n) out.offsets[n + 1] += out.offsets[n];
  out.uses.resize(sorted.size());
  std::vector<Index> fill(out.offsets.begin(), out.offsets.end() - 1);
  for (size_t u = 0; u < sorted.size(); ++u) {
    const auto& k = sorted[u];
    out.uses[fill[k[0]]++] = {{k[1], k[2], k[3]}, static_cast<std::int64_t>(u)};
  }
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, num_nodes, 1024), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t n = r.begin(); n != r.end(); ++n)
          std::sort(out.uses.begin() + out.offsets[n], out.uses.begin() + out.offsets[n + 1]);
      });
  return out;
}

// Calls visit(first, count) for each run of equal faces (in node order).
template <class Visit>
void for_each_face(const FaceUses& f, Visit&& visit) {
  const size_t num_nodes = f.offsets.size() - 1;
  for (size_t n = 0; n < num_nodes; ++n) {
    const size_t end = static_cast<size_t>(f.offsets[n + 1]);
    for (size_t i = static_cast<size_t>(f.offsets[n]); i < end;) {
      size_t j = i + 1;
      while (j < end && f.uses[j].rest == f.uses[i].rest) ++j;
      visit(i, j - i);
      i = j;
    }
  }
}

std::array<Index, 4> oriented_face(const HexMesh& mesh, std::int64_t hex_face) {
  const Hex& hex = mesh.hexes[static_cast<size_t>(hex_face / 6)];
  const auto& corners = hex::kFaces[static_cast<size_t>(hex_face % 6)];
  return {hex[static_cast<size_t>(corners[0])], hex[static_cast<size_t>(corners[1])],
          hex[static_cast<size_t>(corners[2])], hex[static_cast<size_t>(corners[3])]};
}

std::vector<std::array<Index, 4>> boundary_quads_from_uses(const HexMesh& mesh, const FaceUses& f) {
  std::vector<std::int64_t> boundary;
  for_each_face(f, [&](size_t first, size_t count) {
    if (count == 1) boundary.push_back(f.uses[first].hex_face);
  });
  std::sort(boundary.begin(), boundary.end());
  std::vector<std::array<Index, 4>> quads;
  quads.reserve(boundary.size());
  for (std::int64_t hf : boundary) quads.push_back(oriented_face(mesh, hf));
  return quads;
}

// Hexes with the same 8 nodes as an earlier one: each hex's sorted nodes,
// grouped by its smallest node, compared within the group.
Index count_duplicate_hexes(const HexMesh& mesh) {
  const size_t num_hexes = mesh.hexes.size(), num_nodes = mesh.nodes.size();
  std::vector<Hex> sorted(mesh.hexes);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, num_hexes, 4096),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t h = r.begin(); h != r.end(); ++h)
                        std::sort(sorted[h].begin(), sorted[h].end());
                    });
  std::vector<Index> offsets(num_nodes + 1, 0);
  for (const Hex& h : sorted) ++offsets[h[0] + 1];
  for (size_t n = 0; n < num_nodes; ++n) offsets[n + 1] += offsets[n];
  std::vector<Index> order(num_hexes);
  std::vector<Index> fill(offsets.begin(), offsets.end() - 1);
  for (size_t h = 0; h < num_hexes; ++h) order[fill[sorted[h][0]]++] = static_cast<Index>(h);
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, num_nodes, 1024), Index{0},
      [&](const tbb::blocked_range<size_t>& r, Index count) {
        for (size_t n = r.begin(); n != r.end(); ++n) {
          const auto first = order.begin() + offsets[n], last = order.begin() + offsets[n + 1];
          if (last - first < 2) continue;
          std::sort(first, last, [&](Index a, Index b) { return sorted[a] < sorted[b]; });
          for (auto it = first + 1; it != last; ++it) count += sorted[*it] == sorted[*(it - 1)];
        }
        return count;
      },
      std::plus<>());
}

}  // namespace

HexTopologyReport check_hex_topology(const HexMesh& mesh) {
  HexTopologyReport r;
  const FaceUses uses = sorted_face_uses(mesh);
  for_each_face(uses, [&](size_t, size_t count) {
    ++r.num_faces;
    if (count == 1) ++r.num_boundary_faces;
    if (count > 2) ++r.num_faces_shared_by_more_than_two;
  });

  // Boundary edges: 4 per boundary quad, as sorted node pairs.
  const std::vector<std::array<Index, 4>> quads = boundary_quads_from_uses(mesh, uses);
  std::vector<std::array<Index, 2>> edges;
  edges.reserve(4 * quads.size());
  for (const auto& q : quads) {
    for (size_t i = 0; i < 4; ++i) {
      const Index a = q[i], b = q[(i + 1) % 4];
      edges.push_back({std::min(a, b), std::max(a, b)});
    }
  }
  tbb::parallel_sort(edges.begin(), edges.end());
  for (size_t i = 0; i < edges.size();) {
    size_t j = i + 1;
    while (j < edges.size() && edges[j] == edges[i]) ++j;
    if (j - i != 2) ++r.num_boundary_edges_not_shared_by_two;
    i = j;
  }

  std::vector<std::uint8_t> used(mesh.nodes.size(), 0);
  for (const Hex& h : mesh.hexes) {
    for (Index n : h) used[static_cast<size_t>(n)] = 1;
  }
  r.num_unused_nodes = static_cast<Index>(std::count(used.begin(), used.end(), std::uint8_t{0}));

  r.num_duplicate_hexes = count_duplicate_hexes(mesh);
  return r;
}

std::vector<std::array<Index, 4>> boundary_quads(const HexMesh& mesh) {
  return boundary_quads_from_uses(mesh, sorted_face_uses(mesh));
}

nlohmann::json to_json(const HexTopologyReport& r) {
  return {{"num_faces", r.num_faces},
          {"num_boundary_faces", r.num_boundary_faces},
          {"num_faces_shared_by_more_than_two", r.num_faces_shared_by_more_than_two},
          {"num_boundary_edges_not_shared_by_two", r.num_boundary_edges_not_shared_by_two},
          {"num_unused_nodes", r.num_unused_nodes},
          {"num_duplicate_hexes", r.num_duplicate_hexes},
          {"boundary_closed", r.boundary_closed()}};
}

}  // namespace femesh

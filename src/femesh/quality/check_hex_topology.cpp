// Face and edge structure of a hex mesh by sorted face keys; see check_hex_topology.hpp.
#include "femesh/quality/check_hex_topology.hpp"

#include <tbb/parallel_for.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cstdint>
#include <string>

#include "femesh/core/hex_convention.hpp"
#include "femesh/core/error.hpp"

namespace femesh {
namespace {

// A face as its sorted node indices, and where it comes from (6 * hex + face).
struct FaceKey {
  std::array<Index, 4> nodes;
  std::int64_t hex_face;
};

bool operator<(const FaceKey& a, const FaceKey& b) {
  return a.nodes != b.nodes ? a.nodes < b.nodes : a.hex_face < b.hex_face;
}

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

// All 6 #H face keys, sorted so that equal faces are adjacent.
std::vector<FaceKey> sorted_face_keys(const HexMesh& mesh) {
  check_node_indices(mesh);
  std::vector<FaceKey> keys(6 * mesh.hexes.size());
  tbb::parallel_for(size_t{0}, mesh.hexes.size(), size_t{4096}, [&](size_t first) {
    const size_t last = std::min(mesh.hexes.size(), first + 4096);
    for (size_t h = first; h < last; ++h) {
      for (size_t f = 0; f < 6; ++f) {
        FaceKey& k = keys[6 * h + f];
        for (size_t i = 0; i < 4; ++i) {
          k.nodes[i] = mesh.hexes[h][static_cast<size_t>(hex::kFaces[f][i])];
        }
        std::sort(k.nodes.begin(), k.nodes.end());
        k.hex_face = static_cast<std::int64_t>(6 * h + f);
      }
    }
  });
  tbb::parallel_sort(keys.begin(), keys.end());
  return keys;
}

// Calls visit(first, count) for each run of equal faces in sorted keys.
template <class Visit>
void for_each_face(const std::vector<FaceKey>& keys, Visit&& visit) {
  for (size_t i = 0; i < keys.size();) {
    size_t j = i + 1;
    while (j < keys.size() && keys[j].nodes == keys[i].nodes) ++j;
    visit(i, j - i);
    i = j;
  }
}

std::array<Index, 4> oriented_face(const HexMesh& mesh, std::int64_t hex_face) {
  const Hex& hex = mesh.hexes[static_cast<size_t>(hex_face / 6)];
  const auto& corners = hex::kFaces[static_cast<size_t>(hex_face % 6)];
  return {hex[static_cast<size_t>(corners[0])], hex[static_cast<size_t>(corners[1])],
          hex[static_cast<size_t>(corners[2])], hex[static_cast<size_t>(corners[3])]};
}

std::vector<std::array<Index, 4>> boundary_quads_from_keys(const HexMesh& mesh,
                                                           const std::vector<FaceKey>& keys) {
  std::vector<std::int64_t> boundary;
  for_each_face(keys, [&](size_t first, size_t count) {
    if (count == 1) boundary.push_back(keys[first].hex_face);
  });
  std::sort(boundary.begin(), boundary.end());
  std::vector<std::array<Index, 4>> quads;
  quads.reserve(boundary.size());
  for (std::int64_t hf : boundary) quads.push_back(oriented_face(mesh, hf));
  return quads;
}

}  // namespace

HexTopologyReport check_hex_topology(const HexMesh& mesh) {
  HexTopologyReport r;
  const std::vector<FaceKey> keys = sorted_face_keys(mesh);
  for_each_face(keys, [&](size_t, size_t count) {
    ++r.num_faces;
    if (count == 1) ++r.num_boundary_faces;
    if (count > 2) ++r.num_faces_shared_by_more_than_two;
  });

  // Boundary edges: 4 per boundary quad, as sorted node pairs.
  const std::vector<std::array<Index, 4>> quads = boundary_quads_from_keys(mesh, keys);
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

  std::vector<Hex> sorted_hexes = mesh.hexes;
  for (Hex& h : sorted_hexes) std::sort(h.begin(), h.end());
  tbb::parallel_sort(sorted_hexes.begin(), sorted_hexes.end());
  const auto unique_end = std::unique(sorted_hexes.begin(), sorted_hexes.end());
  r.num_duplicate_hexes = static_cast<Index>(sorted_hexes.end() - unique_end);
  return r;
}

std::vector<std::array<Index, 4>> boundary_quads(const HexMesh& mesh) {
  return boundary_quads_from_keys(mesh, sorted_face_keys(mesh));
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

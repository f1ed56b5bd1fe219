// Face and edge structure of a hex mesh by face uses bucketed by their smallest node; see
// check_hex_topology.hpp.
#include "femesh/quality/check_hex_topology.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <string>

#include "femesh/core/error.hpp"
#include "femesh/core/hex_convention.hpp"
#include "femesh/core/huge_pages.hpp"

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

// Face uses (6 hex + face) bucketed by the face's smallest node, and hexes by
// theirs: equal faces (equal hexes) share a bucket, and a bucket holds a
// dozen entries. Only the use is stored (4 bytes), not its nodes: each bucket
// recomputes its faces' nodes from the hexes it names, which lie close in
// memory. Why: at 10^6 hexes storing every use with its sorted nodes took 240
// MB, and first touching that much fresh memory cost more on this project's
// VM than all the comparisons. Counting and filling are parallel (relaxed
// atomic counters); the order inside a bucket is then fixed by sorting it.
struct Buckets {
  std::vector<Index> offsets;        // #N + 1
  std::vector<std::uint32_t> items;  // 6 #H face uses, or #H hexes
};

std::array<Index, 4> sorted_face(const Hex& hex, size_t face) {
  const auto& c = hex::kFaces[face];
  std::array<Index, 4> k = {hex[static_cast<size_t>(c[0])], hex[static_cast<size_t>(c[1])],
                            hex[static_cast<size_t>(c[2])], hex[static_cast<size_t>(c[3])]};
  // A sorting network of 5 compare-exchanges.
  auto order = [&k](size_t a, size_t b) {
    if (k[b] < k[a]) std::swap(k[a], k[b]);
  };
  order(0, 1), order(2, 3), order(0, 2), order(1, 3), order(1, 2);
  return k;
}

Index smallest_face_node(const Hex& hex, size_t face) {
  const auto& c = hex::kFaces[face];
  return std::min({hex[static_cast<size_t>(c[0])], hex[static_cast<size_t>(c[1])],
                   hex[static_cast<size_t>(c[2])], hex[static_cast<size_t>(c[3])]});
}

// Buckets of num_items items; bucket_of(i) is item i's node.
template <class BucketOf>
Buckets bucket_items(size_t num_nodes, size_t num_items, BucketOf&& bucket_of) {
  Buckets b;
  resize_with_huge_pages(b.offsets, num_nodes + 1);
  constexpr size_t kGrain = 1 << 14;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, num_items, kGrain),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t i = r.begin(); i != r.end(); ++i)
                        std::atomic_ref<Index>(b.offsets[bucket_of(i) + 1])
                            .fetch_add(1, std::memory_order_relaxed);
                    });
  for (size_t n = 0; n < num_nodes; ++n) b.offsets[n + 1] += b.offsets[n];
  std::vector<Index> fill(b.offsets.begin(), b.offsets.end() - 1);
  resize_with_huge_pages(b.items, num_items);
  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, num_items, kGrain), [&](const tbb::blocked_range<size_t>& r) {
        for (size_t i = r.begin(); i != r.end(); ++i) {
          const Index at =
              std::atomic_ref<Index>(fill[bucket_of(i)]).fetch_add(1, std::memory_order_relaxed);
          b.items[static_cast<size_t>(at)] = static_cast<std::uint32_t>(i);
        }
      });
  return b;
}

Buckets bucket_face_uses(const HexMesh& mesh) {
  check_node_indices(mesh);
  if (mesh.hexes.size() > std::numeric_limits<std::uint32_t>::max() / 6) {
    throw InputError("mesh",
                     "has more than 715 million hexes, more than the topology check counts");
  }
  return bucket_items(mesh.nodes.size(), 6 * mesh.hexes.size(), [&](size_t use) {
    return static_cast<size_t>(smallest_face_node(mesh.hexes[use / 6], use % 6));
  });
}

// One face use with its three larger nodes (the bucket is the smallest).
struct FaceUse {
  std::array<Index, 3> rest;
  std::uint32_t use;
};

// What one pass over the buckets finds.
struct FaceCounts {
  Index num_faces = 0, num_boundary = 0, num_shared_by_more_than_two = 0;
  std::vector<std::uint32_t> boundary;  // uses of boundary faces, in no particular order

  void join(FaceCounts& other) {
    num_faces += other.num_faces;
    num_boundary += other.num_boundary;
    num_shared_by_more_than_two += other.num_shared_by_more_than_two;
    boundary.insert(boundary.end(), other.boundary.begin(), other.boundary.end());
  }
};

FaceCounts count_faces(const HexMesh& mesh, const Buckets& b) {
  const size_t num_nodes = b.offsets.size() - 1;
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, num_nodes, 2048), FaceCounts{},
      [&](const tbb::blocked_range<size_t>& r, FaceCounts counts) {
        std::vector<FaceUse> row;  // one per task, reused by its buckets
        for (size_t n = r.begin(); n != r.end(); ++n) {
          row.clear();
          for (Index i = b.offsets[n]; i < b.offsets[n + 1]; ++i) {
            const std::uint32_t use = b.items[static_cast<size_t>(i)];
            const std::array<Index, 4> k = sorted_face(mesh.hexes[use / 6], use % 6);
            row.push_back({{k[1], k[2], k[3]}, use});
          }
          std::sort(row.begin(), row.end(), [](const FaceUse& x, const FaceUse& y) {
            return x.rest != y.rest ? x.rest < y.rest : x.use < y.use;
          });
          for (size_t i = 0; i < row.size();) {
            size_t j = i + 1;
            while (j < row.size() && row[j].rest == row[i].rest) ++j;
            ++counts.num_faces;
            if (j - i == 1) {
              ++counts.num_boundary;
              counts.boundary.push_back(row[i].use);
            }
            if (j - i > 2) ++counts.num_shared_by_more_than_two;
            i = j;
          }
        }
        return counts;
      },
      [](FaceCounts a, FaceCounts b2) {
        a.join(b2);
        return a;
      });
}

std::array<Index, 4> oriented_face(const HexMesh& mesh, std::uint32_t use) {
  const Hex& hex = mesh.hexes[use / 6];
  const auto& corners = hex::kFaces[use % 6];
  return {hex[static_cast<size_t>(corners[0])], hex[static_cast<size_t>(corners[1])],
          hex[static_cast<size_t>(corners[2])], hex[static_cast<size_t>(corners[3])]};
}

// Boundary quads by hex, then by face of hex::kFaces.
std::vector<std::array<Index, 4>> oriented_quads(const HexMesh& mesh,
                                                 std::vector<std::uint32_t> boundary) {
  tbb::parallel_sort(boundary.begin(), boundary.end());
  std::vector<std::array<Index, 4>> quads;
  quads.reserve(boundary.size());
  for (std::uint32_t use : boundary) quads.push_back(oriented_face(mesh, use));
  return quads;
}

// Hexes with the same 8 nodes as an earlier one, bucketed by their smallest node.
Index count_duplicate_hexes(const HexMesh& mesh) {
  const Buckets b = bucket_items(mesh.nodes.size(), mesh.hexes.size(), [&](size_t h) {
    const Hex& hex = mesh.hexes[h];
    return static_cast<size_t>(*std::min_element(hex.begin(), hex.end()));
  });
  const size_t num_nodes = mesh.nodes.size();
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, num_nodes, 2048), Index{0},
      [&](const tbb::blocked_range<size_t>& r, Index count) {
        std::vector<Hex> row;
        for (size_t n = r.begin(); n != r.end(); ++n) {
          if (b.offsets[n + 1] - b.offsets[n] < 2) continue;
          row.clear();
          for (Index i = b.offsets[n]; i < b.offsets[n + 1]; ++i) {
            Hex h = mesh.hexes[b.items[static_cast<size_t>(i)]];
            std::sort(h.begin(), h.end());
            row.push_back(h);
          }
          std::sort(row.begin(), row.end());
          for (size_t i = 1; i < row.size(); ++i) count += row[i] == row[i - 1];
        }
        return count;
      },
      std::plus<>());
}

}  // namespace

HexTopologyReport check_hex_topology(const HexMesh& mesh) {
  HexTopologyReport r;
  FaceCounts faces;
  {
    const Buckets uses = bucket_face_uses(mesh);
    faces = count_faces(mesh, uses);
  }  // the buckets are freed before the duplicate check allocates its own
  r.num_faces = faces.num_faces;
  r.num_boundary_faces = faces.num_boundary;
  r.num_faces_shared_by_more_than_two = faces.num_shared_by_more_than_two;

  // Boundary edges: 4 per boundary quad, as sorted node pairs.
  const std::vector<std::array<Index, 4>> quads = oriented_quads(mesh, std::move(faces.boundary));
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
  return oriented_quads(mesh, count_faces(mesh, bucket_face_uses(mesh)).boundary);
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

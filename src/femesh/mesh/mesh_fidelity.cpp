#include "femesh/mesh/mesh_fidelity.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <unordered_map>
#include <unordered_set>

#include "femesh/mesh/voxel_hex_mesh.hpp"

namespace femesh {
namespace {

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
}

struct Distances {
  double max = 0, sum = 0;
};

// Largest and summed distance of the points to the index's surface, in parallel.
Distances distances_to(const ClosestPointIndex& index, const std::vector<Vec3>& points) {
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, points.size(), 1024), Distances{},
      [&](const tbb::blocked_range<size_t>& r, Distances d) {
        for (size_t i = r.begin(); i != r.end(); ++i) {
          const double x = std::sqrt(index.closest(points[i]).distance_squared);
          d.max = std::max(d.max, x);
          d.sum += x;
        }
        return d;
      },
      [](Distances a, const Distances& b) {
        a.max = std::max(a.max, b.max);
        a.sum += b.sum;
        return a;
      });
}

}  // namespace

Index surface_euler_characteristic(const TriangleSurface& s) {
  std::unordered_set<Index> points;
  std::unordered_map<std::uint64_t, int> edges;
  for (const Tri& t : s.triangles) {
    for (int c = 0; c < 3; ++c) {
      points.insert(t[c]);
      ++edges[edge_key(t[c], t[(c + 1) % 3])];
    }
  }
  // Each hole capped by a disk adds one face: count the boundary loops (the
  // components of the edges used once, by union-find over their ends).
  std::unordered_map<Index, Index> parent;
  std::function<Index(Index)> find = [&](Index v) {
    while (parent[v] != v) v = parent[v] = parent[parent[v]];
    return v;
  };
  for (const auto& [k, uses] : edges) {
    if (uses != 1) continue;
    const Index a = static_cast<Index>(k >> 32), b = static_cast<Index>(k & 0xFFFFFFFFu);
    if (!parent.count(a)) parent[a] = a;
    if (!parent.count(b)) parent[b] = b;
    parent[find(a)] = find(b);
  }
  Index loops = 0;
  for (const auto& [v, p] : parent) loops += find(v) == v;
  return static_cast<Index>(points.size()) - static_cast<Index>(edges.size()) + s.num_triangles() +
         loops;
}

Index boundary_euler_characteristic(const HexMesh& mesh) {
  const auto quads = boundary_quads(mesh.hexes);
  // Sorted keys, not hash sets: one pass to collect, a parallel sort (the
  // sets cost most of the topology check at 10^6 hexes).
  std::vector<std::uint8_t> used(mesh.nodes.size(), 0);
  std::vector<std::uint64_t> edges(4 * quads.size());
  Index points = 0;
  for (size_t f = 0; f < quads.size(); ++f) {
    const auto& q = quads[f];
    for (int c = 0; c < 4; ++c) {
      points += used[q[c]] ? 0 : 1;
      used[q[c]] = 1;
      edges[4 * f + c] = edge_key(q[c], q[(c + 1) % 4]);
    }
  }
  tbb::parallel_sort(edges.begin(), edges.end());
  const auto num_edges = std::unique(edges.begin(), edges.end()) - edges.begin();
  return points - static_cast<Index>(num_edges) + static_cast<Index>(quads.size());
}

MeshTopology mesh_topology(const TriangleSurface& surface, const HexMesh& mesh) {
  return {surface_euler_characteristic(surface), boundary_euler_characteristic(mesh)};
}

MeshFidelity mesh_fidelity(const TriangleSurface& surface, const ClosestPointIndex& surface_index,
                           const HexMesh& mesh) {
  return boundary_fidelity(surface, surface_index, mesh.nodes, boundary_quads(mesh.hexes));
}

MeshFidelity boundary_fidelity(const TriangleSurface& surface,
                               const ClosestPointIndex& surface_index,
                               const std::vector<Vec3>& nodes,
                               const std::vector<std::array<Index, 4>>& quads) {
  MeshFidelity f;
  f.diagonal = surface.bounds().diagonal();
  if (quads.empty()) return f;
  TriangleSurface boundary;
  boundary.points = nodes;
  std::vector<Vec3> from_mesh;
  std::vector<std::uint8_t> used(nodes.size(), 0);
  for (const auto& q : quads) {
    boundary.triangles.push_back({q[0], q[1], q[2]});
    boundary.triangles.push_back({q[0], q[2], q[3]});
    Vec3 centre = Vec3::Zero();
    for (Index n : q) {
      centre += nodes[n] / 4.0;
      if (!used[n]) from_mesh.push_back(nodes[n]);
      used[n] = 1;
    }
    from_mesh.push_back(centre);
  }
  std::vector<Vec3> from_surface = surface.points;
  for (const Tri& t : surface.triangles)
    from_surface.push_back((surface.points[t[0]] + surface.points[t[1]] + surface.points[t[2]]) /
                           3.0);
  const ClosestPointIndex boundary_index(boundary);
  const Distances s2m = distances_to(boundary_index, from_surface);
  const Distances m2s = distances_to(surface_index, from_mesh);
  f.surface_to_mesh_max = s2m.max;
  f.surface_to_mesh_mean = s2m.sum / double(from_surface.size());
  f.mesh_to_surface_max = m2s.max;
  f.mesh_to_surface_mean = m2s.sum / double(from_mesh.size());
  return f;
}

nlohmann::json to_json(const MeshTopology& t) {
  return {{"surface_euler_characteristic", t.surface_euler},
          {"boundary_euler_characteristic", t.boundary_euler},
          {"kept", t.kept()}};
}

nlohmann::json to_json(const MeshFidelity& f) {
  auto rel = [&](double x) { return f.diagonal > 0 ? x / f.diagonal : 0.0; };
  return {{"diagonal", f.diagonal},
          {"surface_to_mesh",
           {{"max", f.surface_to_mesh_max},
            {"mean", f.surface_to_mesh_mean},
            {"max_relative", rel(f.surface_to_mesh_max)},
            {"mean_relative", rel(f.surface_to_mesh_mean)}}},
          {"mesh_to_surface",
           {{"max", f.mesh_to_surface_max},
            {"mean", f.mesh_to_surface_mean},
            {"max_relative", rel(f.mesh_to_surface_max)},
            {"mean_relative", rel(f.mesh_to_surface_mean)}}},
          {"worst_relative", f.worst_relative()}};
}

}  // namespace femesh

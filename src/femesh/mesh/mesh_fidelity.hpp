// How faithful a hex mesh is to its surface: topology and distances.
//
// Topology: the Euler characteristic V - E + F of the surface (its cleaned
// triangles, each open hole capped: + 1 per boundary loop) and of the mesh's boundary quads; equal
// means the genus and the number of pieces are kept (a box meshing a torus has 2 against 0: its
// hole was filled). Fidelity: the distance from the surface to the mesh boundary (the surface's
// points and triangle centroids to the boundary quads, each split into two triangles) and back (the
// boundary nodes and quad centres to the surface), the largest and the mean, also over the
// surface's bounding-box diagonal. Cost: O((#P + #T) log #Q + (#N + #Q) log #T).
#pragma once

#include <array>
#include <nlohmann/json_fwd.hpp>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct MeshTopology {
  Index surface_euler = 0;
  Index boundary_euler = 0;
  bool kept() const { return surface_euler == boundary_euler; }
};

struct MeshFidelity {
  double diagonal = 0;
  double surface_to_mesh_max = 0, surface_to_mesh_mean = 0;
  double mesh_to_surface_max = 0, mesh_to_surface_mean = 0;
  double worst_relative() const {
    return diagonal > 0 ? std::max(surface_to_mesh_max, mesh_to_surface_max) / diagonal : 0;
  }
};

// V - E + F of a surface (the points its triangles use), plus one per
// boundary loop: the characteristic of the surface with its holes capped, so
// that an open bone (a triangle missing, or cut at the scan's end) compares
// with its closed mesh.
Index surface_euler_characteristic(const TriangleSurface& surface);
// ... of a hex mesh's boundary quads.
Index boundary_euler_characteristic(const HexMesh& mesh);

MeshTopology mesh_topology(const TriangleSurface& surface, const HexMesh& mesh);
MeshFidelity mesh_fidelity(const TriangleSurface& surface, const ClosestPointIndex& surface_index,
                           const HexMesh& mesh);

// The same distances for a boundary given as quads of `nodes` (a block mesh's
// exterior faces, without finding them among every hex's faces).
MeshFidelity boundary_fidelity(const TriangleSurface& surface,
                               const ClosestPointIndex& surface_index,
                               const std::vector<Vec3>& nodes,
                               const std::vector<std::array<Index, 4>>& quads);

nlohmann::json to_json(const MeshTopology& t);
nlohmann::json to_json(const MeshFidelity& f);

}  // namespace femesh

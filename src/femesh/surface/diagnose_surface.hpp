// What is wrong with a triangle surface, before meshing it.
//
// Input: a surface (#P points, #T triangles), any units.
// Counts, over the undirected edges (an edge is the pair of its end points):
//   boundary edges   used by one triangle (a hole or an open rim);
//   boundary loops   connected chains of boundary edges;
//   non-manifold     edges used by three or more triangles, and vertices where
//                    fans of triangles that share no edge touch (a bow-tie);
//   inconsistent     edges whose two triangles traverse them in the same
//                    direction (a flipped neighbour);
//   components       sets of triangles connected through shared edges;
// and the geometry: area, the signed volume (signed_volume) and its absolute
// value, bounds, and a guess of the units from the largest extent (a bone is
// between 2 mm and 2 m long: under 2 means metres). Degenerate triangles
// (a repeated corner, or an area <= 1e-14 × diagonal^2) are counted.
// Complexity O(#P + #T log #T).
#pragma once

#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

#include "femesh/core/types.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct SurfaceDiagnosis {
  Index num_points = 0;  // used by at least one triangle
  Index num_triangles = 0;
  Index num_edges = 0;
  Index num_boundary_edges = 0;
  Index num_boundary_loops = 0;
  Index num_nonmanifold_edges = 0;
  Index num_nonmanifold_vertices = 0;
  Index num_inconsistent_edges = 0;  // two triangles traversing the edge the same way
  Index num_degenerate_triangles = 0;
  Index num_components = 0;
  Index euler_characteristic = 0;  // points - edges + triangles; 2 for one closed genus-0 surface
  bool orientation_consistent = true;
  bool inside_out = false;       // closed, manifold, consistent, and negative signed volume
  double signed_volume = 0.0;    // units^3; meaningful only if closed
  double enclosed_volume = 0.0;  // |signed_volume|
  double area = 0.0;             // units^2
  Bounds bounds;
  std::string units_guess;   // "m" or "mm" ("" for an empty surface)
  std::string units_reason;  // why, in one sentence

  bool closed() const { return num_triangles > 0 && num_boundary_edges == 0; }
  bool manifold() const { return num_nonmanifold_edges == 0 && num_nonmanifold_vertices == 0; }
  // One sentence per defect, naming it: "open surface: 3 boundary edges in 1 loop".
  // Empty for a closed, manifold, outward, single-component surface.
  std::vector<std::string> defects() const;
};

SurfaceDiagnosis diagnose_surface(const TriangleSurface& surface);

// Every field above, plus "closed", "manifold" and "defects".
nlohmann::json to_json(const SurfaceDiagnosis& diagnosis);

}  // namespace femesh

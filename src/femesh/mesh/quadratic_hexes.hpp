// The mid-edge nodes that turn a hex mesh's 8-node elements into 20-node
// serendipity elements (Abaqus C3D20 / C3D20R, VTK_QUADRATIC_HEXAHEDRON,
// FEBio hex20, Gmsh 17), with the boundary's mid-edge nodes on the surface.
//
// One node per unique edge, shared by the elements around it, at the edge's
// midpoint. With a surface given, an edge whose two ends are on the surface
// (mesh.node_on_surface) and which lies on a boundary face of the mesh (an
// edge across the inside between two surface nodes stays straight) gets its
// node at the surface's closest point to the midpoint, so that the quadratic
// boundary follows the bone. Then every element is checked: det J of the
// 20-node map at its 27 Gauss points (3x3x3) and 8 corners must be > 0. Where
// projecting made it non-positive, the element's projected nodes are pulled
// back together toward their straight midpoints by bisection on the fraction
// of the move (at most `bisection_steps` halvings), repeated over rounds
// since a pulled node is shared; such nodes are counted.
//
// Input: mesh.nodes (#N), mesh.hexes (#H, VTK order), mesh.node_on_surface
// (#N, or empty: no node is projected); surface: null for straight edges.
// Output: edge_nodes (#E coordinates) and, per hex, the index into
// edge_nodes of each of its 12 edges in Abaqus order (9..20: edges 1-2, 2-3,
// 3-4, 4-1, 5-6, 6-7, 7-8, 8-5, 1-5, 2-6, 3-7, 4-8).
// Cost: O(#H log #H) for the edge sort, one closest-point query per boundary
// edge, 35 3x3 determinants per element per round; parallel (oneTBB), no
// per-element allocation.
#pragma once

#include <array>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

// Corner pairs (0-based, VTK order) of the 12 edges in C3D20 order.
inline constexpr std::array<std::array<int, 2>, 12> kHexEdgeCorners = {{
    {0, 1},
    {1, 2},
    {2, 3},
    {3, 0},
    {4, 5},
    {5, 6},
    {6, 7},
    {7, 4},
    {0, 4},
    {1, 5},
    {2, 6},
    {3, 7},
}};

struct QuadraticHexOptions {
  int bisection_steps = 12;  // halvings of the pulled-back fraction: 2^-12 of the move
  int max_rounds = 8;        // after these, offending elements' projected nodes go straight
};

struct QuadraticHexes {
  std::vector<Vec3> edge_nodes;                  // #E
  std::vector<std::array<Index, 12>> hex_edges;  // #H, indices into edge_nodes
  Index num_on_surface = 0;   // edge nodes projected onto the surface (pulled back or not)
  Index num_pulled_back = 0;  // of those, nodes moved back toward the midpoint
  Index num_invalid = 0;      // elements with det J <= 0 somewhere even with straight edges
};

QuadraticHexes quadratic_hexes(const HexMesh& mesh, const SurfaceConstraint* surface,
                               const QuadraticHexOptions& options = {});

// The smallest det J of the 20-node element with nodes x (Abaqus order) over
// its 27 Gauss points and 8 corners. O(1).
double min_quadratic_hex_jacobian(const std::array<Vec3, 20>& x);

}  // namespace femesh

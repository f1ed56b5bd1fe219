// Untangling: moving nodes until no hex has a non-positive corner Jacobian.
//
// Projection of a block onto a bone and transfinite interpolation of its faces
// can fold elements, mostly near the block's edges and where opposite faces'
// grids disagree. This pass repairs them locally, in the spirit of Knupp's
// node-wise untangling (Knupp 2001, "Hexahedral and tetrahedral mesh
// untangling"): each corner determinant of a hex is an affine function of any
// single node's position, so for one node the problem
//     maximise  min_c  det_c(x) / size_c^3     over incident corners c
// is a small linear max-min problem, solved by soft-min ascent with a line
// search on the exact affine model and a trust radius of a fraction of the
// node's shortest edge. Nodes on the surface move in the tangent plane and are
// re-projected (closest point), so they stay exactly on it. Gauss-Seidel
// sweeps visit only the nodes of inverted hexes (a corner or the centre with a
// determinant <= 0), until none remains or the count stops falling.
//
// A move is kept only if it leaves fewer folded corners around the node, or as
// many and a better worst one, so a valid mesh stays valid and a fold never
// spreads to a corner that was fine.
// Cost: O(sweeps * #bad nodes * 30); nothing when the mesh is already valid.
#pragma once

#include "femesh/mesh/hex_mesh.hpp"
#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

struct UntangleOptions {
  int max_sweeps = 200;          // 0 disables untangling
  int max_stagnant_sweeps = 10;  // stop after this many sweeps without fewer inverted hexes
  // Stop once this many node optimizations per mesh node have been spent: a
  // mesh folded everywhere is beyond local repair and must not take minutes.
  double max_moves_per_node = 2.0;
  // Leave a mesh alone if more than this fraction of its hexes are inverted:
  // that is a wrong block topology, which local moves cannot mend.
  double max_inverted_fraction = 0.05;
  // Aim: every scaled corner determinant (det / product of the 3 edge lengths)
  // of a touched hex at least this, so repaired hexes are not left at 1e-9.
  double target_scaled_det = 0.02;
};

struct UntangleReport {
  Index num_inverted_before = 0;  // hexes with a corner determinant <= 0
  Index num_inverted_after = 0;
  int num_sweeps = 0;
  Index num_node_moves = 0;
  bool skipped = false;  // too many inverted hexes to try
};

// Nodes with node_on_surface[n] == 1 slide on `surface` (or stay fixed if null).
UntangleReport untangle_hexes(HexMesh& mesh, const SurfaceConstraint* surface,
                              const UntangleOptions& options = {});

}  // namespace femesh

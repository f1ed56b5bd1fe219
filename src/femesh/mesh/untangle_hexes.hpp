// Untangling: moving nodes until every hex's Jacobian is positive everywhere.
//
// Projection of a block onto a bone and transfinite interpolation of its faces
// can fold elements, mostly near the block's edges and where opposite faces'
// grids disagree. A hex counts as inverted unless all 27 Bernstein
// coefficients of its Jacobian determinant are positive (quality/
// jacobian_bernstein.hpp): that proves det J > 0 in the whole element, at the
// solver's Gauss points too, where positive corners alone do not.
//
// This pass repairs them locally, in the spirit of Knupp's node-wise
// untangling (Knupp 2001, "Hexahedral and tetrahedral mesh untangling"):
// every Bernstein coefficient is an affine function of any single node's
// position, so for one node the problem
//     maximise  min_q  b_q(x) / size^3     over the incident hexes' coefficients
// is a small linear max-min problem, solved by steepest ascent of the minimum
// (the smallest vector in the hull of the nearly active gradients) with a line
// search on the exact affine model and a trust radius of a fraction of the
// node's mean edge. Nodes on the surface move in the tangent plane and are
// re-projected (closest point), so they stay exactly on it. Gauss-Seidel
// sweeps visit only the nodes of inverted and nearly inverted hexes, until
// none is inverted or the count stops falling.
//
// A move is kept only if it leaves fewer non-positive coefficients around the
// node, or as many and a better worst one, so a valid mesh stays valid and a
// fold never spreads to a hex that was fine.
// Cost: one pass over the hexes, then O(sweeps * #bad nodes * 8 * 27) with
// only the hexes around moved nodes re-examined; nothing when already valid.
#pragma once

#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

struct UntangleOptions {
  int max_sweeps = 200;  // 0 disables untangling
  // Stop unless every `progress_window` sweeps leave at most this fraction of
  // the inverted hexes of the window's start: `min_window_reduction` while
  // few are left (sweeps are cheap and a stubborn fold is worth finishing),
  // `min_window_reduction_many` above `many_inverted` (a mesh folded in
  // thousands of places that improves slowly does not fit its blocks).
  int progress_window = 4;
  double min_window_reduction = 0.8;
  double min_window_reduction_many = 0.5;
  Index many_inverted = 1000;
  // Stop once this many node optimizations per mesh node have been spent: a
  // mesh folded everywhere is beyond local repair and must not take minutes.
  double max_moves_per_node = 2.0;
  // Leave a mesh alone if more than this fraction of its hexes are inverted:
  // that is a wrong block topology, which local moves cannot mend.
  double max_inverted_fraction = 0.05;
  // Aim: every Bernstein coefficient of a touched hex at least this times its
  // size^3 (mean edge cubed), so repaired hexes are not left at 1e-9.
  double target_scaled_det = 0.02;
};

struct UntangleReport {
  Index num_inverted_before = 0;  // hexes not proven valid (a Bernstein coefficient <= 0)
  Index num_inverted_after = 0;
  int num_sweeps = 0;
  Index num_node_moves = 0;
  bool skipped = false;  // too many inverted hexes to try
};

// Nodes with node_on_surface[n] == 1 slide on `surface` (or stay fixed if null).
UntangleReport untangle_hexes(HexMesh& mesh, const SurfaceConstraint* surface,
                              const UntangleOptions& options = {});

}  // namespace femesh

// The last resort for validity: surface nodes that no placement on the surface
// can make valid leave it, as little as they can.
//
// Why: some folds cannot be mended with every boundary node on the surface
// (docs/optimization.md, "What it does not do"): a hex with three faces on a
// flat or concave stretch, a block edge across a sharp feature no block edge
// follows (the CT femur's cut). A mesh with an invalid element is useless to a
// solver; a boundary node a fraction of an element inside the bone is not.
// So, when hexes are still invalid after optimization:
//   1. the surface nodes of the invalid hexes (and of the hexes within
//      `release_rings` node rings of them) are released: they move freely in
//      space, and the optimizer's untangling (optimize_hexes, improvement off)
//      runs again, every other surface node still sliding;
//   2. each released node is pulled back towards its closest surface point,
//      by bisection: the longest step of 1, 1/2, ... 1/2^bisections of the
//      way that keeps every hex around it valid (no coefficient of det J below
//      the smaller of what it had and `floor` size^3); `pull_sweeps` sweeps,
//      in a fixed order (deterministic). A node that reaches the surface is
//      exactly on it.
// The report says how many nodes left the surface and how far (max_off_surface,
// in surface units): the price of validity, stated rather than hidden. Nodes
// stay flagged on_surface (they are the mesh's boundary). A valid mesh is not
// touched. Cost: one optimize_hexes call on the released region, plus
// O(pull_sweeps * bisections * released * 8) hex evaluations.
#pragma once

#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/optimize_hexes.hpp"
#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

struct RestoreValidityOptions {
  int release_rings = 1;
  int pull_sweeps = 8;
  int bisections = 12;
  double floor = 0.02;  // relative to the hex's mean edge cubed
};

struct RestoreValidityReport {
  bool ran = false;
  Index invalid_before = 0;
  Index invalid_after = 0;
  Index nodes_released = 0;
  Index nodes_off_surface = 0;  // released nodes that did not get back onto the surface
  double max_off_surface = 0;   // their largest distance to it
  OptimizeReport untangle;      // the optimizer's run with the nodes released
};

RestoreValidityReport restore_validity(HexMesh& mesh, const SurfaceConstraint& surface,
                                       const OptimizeOptions& untangle,
                                       const RestoreValidityOptions& options = {});

}  // namespace femesh

// Max-min angle improvement of a quad mesh lying on a triangle surface.
//
// Closest-point projection of a block and Laplacian smoothing leave the quads
// where three blocks' faces meet on the bone (an O-grid's corners) with
// corner angles of 170-180 degrees: the three block edges land on the surface
// almost in line. A hex standing on such a quad can be no better than the
// quad's sine at its worst corner, whatever the interior does, so the
// boundary layer and the optimizer inherit it.
//
// This pass moves the nodes in `which` on the surface, one at a time, to
// raise the worst corner of the quads around them. A corner's quality is the
// sine of its angle in the quad's plane (its diagonals' normal), negative at a
// reflex corner or where that plane is turned over against the surface's
// normal at the node (a quad folded over on the surface): the 2D scaled
// Jacobian, measured on the bone. A node whose worst corner is below
// `search_below` tries moves in its tangent plane (8 directions and towards
// each neighbour, at 1/4, 1/16 and 1/64 of its mean edge), each put back on
// the surface by its exact closest point, and keeps the one that raises its
// worst corner most; it never lowers it. Nodes move in colour classes (no two
// sharing a quad), in parallel, with a result independent of thread count.
//
// Quads must be wound consistently, outwards; the surface's orientation
// need not be: each node's normal takes the sign of its quads' normals.
// Cost: O(sweeps * #searched * 40 closest-point queries), parallel.
#pragma once

#include <array>
#include <vector>

#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

struct SurfaceQuadOptions {
  int sweeps = 30;            // at most; 0 disables the pass
  double search_below = 0.6;  // nodes whose worst corner sine is below this search
};

struct SurfaceQuadReport {
  int sweeps = 0;           // sweeps run (stops early once nothing moves)
  Index moves = 0;          // accepted node moves, over all sweeps
  double min_before = 1.0;  // worst corner sine over the quads around `which`
  double min_after = 1.0;
};

SurfaceQuadReport improve_surface_quads(const SurfaceConstraint& surface,
                                        const std::vector<std::array<Index, 4>>& quads,
                                        const std::vector<Index>& which,
                                        const SurfaceQuadOptions& options,
                                        std::vector<Vec3>& nodes);

}  // namespace femesh

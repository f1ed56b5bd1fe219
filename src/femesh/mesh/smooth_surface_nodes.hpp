// Laplacian smoothing of surface nodes, each iteration followed by re-projection.
//
// Every node in `which` moves by relax * (mean(neighbours) - x) along
// `adjacency` (Jacobi: all moves from the previous positions), restricted to
// the surface's tangent plane at x, then back onto the surface by closest-point
// projection. Tangential moves (Botsch & Kobbelt's tangential relaxation) keep
// nodes from being drawn onto convex ridges, where the plain average lands off
// the surface and its closest point is the ridge. Closest-point projection of a box
// crowds nodes where the box's edges and corners land; smoothing on the
// surface spreads them out again while keeping them exactly on it.
// Cost: O(iterations * #which log #T), parallel.
#pragma once

#include <vector>

#include "femesh/mesh/node_adjacency.hpp"
#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

struct SmoothOptions {
  int iterations = 80;  // 0 disables smoothing
  double relax = 0.5;   // fraction of the Laplacian move, in (0, 1]
};

void smooth_surface_nodes(const SurfaceConstraint& surface, const NodeAdjacency& adjacency,
                          const std::vector<Index>& which, const SmoothOptions& options,
                          std::vector<Vec3>& nodes);

}  // namespace femesh

// Laplacian smoothing of surface nodes, each iteration followed by re-projection.
//
// Every node in `which` moves to (1 - relax) x + relax * mean(neighbours) along
// `adjacency` (Jacobi: all moves from the previous positions), then back onto
// the surface by closest-point projection. Closest-point projection of a box
// crowds nodes where the box's edges and corners land; smoothing on the
// surface spreads them out again while keeping them exactly on it.
// Cost: O(iterations * #which log #T), parallel.
#pragma once

#include <vector>

#include "femesh/mesh/node_adjacency.hpp"
#include "femesh/surface/closest_point_index.hpp"

namespace femesh {

struct SmoothOptions {
  int iterations = 20;  // 0 disables smoothing
  double relax = 0.5;   // fraction of the Laplacian move, in (0, 1]
};

void smooth_surface_nodes(const ClosestPointIndex& surface, const NodeAdjacency& adjacency,
                          const std::vector<Index>& which, const SmoothOptions& options,
                          std::vector<Vec3>& nodes);

}  // namespace femesh

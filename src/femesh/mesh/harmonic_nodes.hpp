// Discrete harmonic positions of free nodes: the converged Laplacian smoothing.
//
// Every node in `which` is placed at the mean of its neighbours along
// `adjacency`, all at once: the sparse system  deg(n) x_n - sum_m x_m = 0
// (neighbours not in `which` are fixed and move to the right-hand side),
// solved for the three coordinates by Jacobi-preconditioned conjugate
// gradients from the nodes' current positions. This is what Jacobi Laplacian
// smoothing tends to, but reached in O(grid size) iterations instead of
// O(grid size^2): a block of 40 nodes per side needs about 50 iterations
// where Jacobi sweeps need thousands, so the result no longer depends on an
// iteration count that is "enough" for small meshes only.
//
// It stops when the root-mean-square distance of the nodes from their
// neighbours' mean is below tolerance * (mean neighbour distance), or after
// max_iterations. Reductions are deterministic (fixed partition), so a build
// is bit-for-bit reproducible at any thread count.
// Cost: O(iterations * #adjacency entries of `which`), parallel.
#pragma once

#include <vector>

#include "femesh/mesh/node_adjacency.hpp"

namespace femesh {

struct HarmonicOptions {
  int max_iterations = 200;  // 0 leaves the nodes where they are
  double tolerance = 1e-4;
};

struct HarmonicReport {
  int iterations = 0;
  double relative_residual = 0.0;  // at the end, in the units of `tolerance`
};

HarmonicReport harmonic_nodes(const NodeAdjacency& adjacency, const std::vector<Index>& which,
                              const HarmonicOptions& options, std::vector<Vec3>& nodes);

}  // namespace femesh

// Laplacian smoothing of surface nodes, kept on the surface.
//
// Every node in `which` moves by relax * (mean(neighbours) - x) along
// `adjacency`, restricted to the surface's tangent plane at x, and is put back
// onto the surface by exact closest-point projection every `project_every`
// iterations (and at the end, so every node ends exactly on the surface).
// Tangential moves (Botsch & Kobbelt's tangential relaxation) keep nodes from
// being drawn onto convex ridges, where the plain average lands off the
// surface and its closest point is the ridge. Closest-point projection of a
// box crowds nodes where the box's edges and corners land; smoothing on the
// surface spreads them out again.
//
// The sweeps are Gauss-Seidel by colour (neighbours never share a colour, so
// each colour moves in parallel and the result does not depend on the thread
// count) with over-relaxation: SOR at relax 1.7 converges in O(n) sweeps on a
// face of n x n nodes where Jacobi needs O(n^2), which is what makes a 10^5
// hex rebuild interactive. Larger relax (1.85) converges faster still but
// settles into a limit cycle on faceted surfaces. Smoothing stops when the RMS
// move of an iteration falls below `tolerance` mean edge lengths.
// Cost: O(iterations * #which * (degree + log #T / project_every)), parallel.
#pragma once

#include <vector>

#include "femesh/mesh/node_adjacency.hpp"
#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

struct SmoothOptions {
  int iterations = 200;  // at most; 0 disables smoothing
  double relax = 1.7;    // over-relaxation of the Laplacian move, in (0, 2)
  // Stop once the nodes' RMS move in an iteration is below this fraction of
  // the mean edge length.
  double tolerance = 7e-3;
  int project_every = 4;  // iterations between closest-point projections
};

struct SmoothReport {
  int iterations = 0;
  double rms_move = 0.0;  // in the last iteration
};

SmoothReport smooth_surface_nodes(const SurfaceConstraint& surface, const NodeAdjacency& adjacency,
                                  const std::vector<Index>& which, const SmoothOptions& options,
                                  std::vector<Vec3>& nodes);

}  // namespace femesh

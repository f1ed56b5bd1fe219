// The elliptic (Winslow) interior: free nodes moved until the mesh is a
// discrete solution of the inverse Laplace equations.
//
// Winslow (1967) and Thompson, Thames & Mastin (1974) generate a structured
// grid x(xi) whose computational coordinates xi are harmonic functions of x.
// Inverted, that is, for x:   sum_ij g^ij d2x / (dxi_i dxi_j) = 0,
// with g^ij the contravariant metric (the inverse of g_ij = x_xi_i . x_xi_j).
// Unlike the plain Laplacian (harmonic x), its solutions do not fold for
// convex-enough boundaries and stay smooth and orthogonal-ish near curved ones,
// the standard interior of structured and multiblock meshers.
//
// Discretized with central differences on each free node's 3 x 3 x 3 logical
// stencil. The stencil comes from the hex connectivity, not from a block's
// (i, j, k), so it runs across shared block faces: a node with 8 hexes around
// it whose 6 edge neighbours pair up into 3 opposite pairs is regular, and its
// 8 hexes place the 26 neighbours. Other nodes (along block edges shared by 3
// or 5 blocks, at structure vertices) are irregular and take the mean of their
// hex-edge neighbours. The scaled cofactor matrix of g_ij stands in for g^ij
// (the equation is homogeneous). Point iterations, Gauss-Seidel by colour
// (deterministic at any thread count), from the nodes' current positions
// (the pipeline starts from the harmonic interior); they stop when the RMS
// update falls below tolerance mean edge lengths or after max_iterations.
// Cost: O(iterations * #which * 27), parallel.
//
// Nested start (with `coarser` levels, mesh/winslow_levels.hpp): point
// sweeps damp the short waves of the error at once but the long ones in
// sweeps proportional to the grid's width squared (a sphere's 80^3 block hit
// the 300-sweep cap 24x above tolerance). So the same equations are first
// solved on the coarsest level (every 2^s-th node of each block), its moves
// interpolated to the next finer level's other nodes, and so on up: each
// level starts with its long waves already right, and the fine sweeps only
// have the short ones left (the sphere's 80^3 block: 169 sweeps to
// tolerance, and 312 on its 40^3 to 5^3 levels, where alone it stopped at
// the 300-sweep cap 24x above it). A coarse sweep costs 1/8 of one on the
// level below.
#pragma once

#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

struct WinslowOptions {
  int max_iterations = 300;
  double tolerance = 1e-4;
  // Successive over-relaxation, in (0, 2). Plain Gauss-Seidel (1) needs
  // sweeps in proportion to the grid's width squared: on a sphere's 40^3
  // block it stopped at 300 sweeps, 4x above tolerance, where 1.8 met it in
  // 58 with the same final minimum scaled Jacobian. But 1.8 by default left
  // the CT femur's default mesh with an invalid hex (min SJ -0.04 against
  // 0.107) and four times slower, as the stages after it had more to repair,
  // so the default stays 1. With irregular nodes at most 1 in any case.
  double relax = 1.0;
  // Where the caller has coarser levels: start from them (see above).
  bool nested = true;
};

struct WinslowReport {
  int iterations = 0;              // sweeps on the mesh itself
  int coarse_sweeps = 0;           // sweeps on the coarser levels, all levels summed
  int levels = 1;                  // the mesh and its coarser levels
  double relative_residual = 0.0;  // the last RMS update / mean edge length
  Index regular_nodes = 0;         // with a full 27-node stencil
  Index irregular_nodes = 0;       // Laplacian instead
};

// A coarser level of the mesh for the nested start: its hexes, whose corners
// are nodes of the mesh (every other node of the level below, block by
// block), and, for each node of the level below that is not on this level,
// the nodes of this level whose mean move it takes: fine[q] takes the mean
// of parents[parent_offsets[q] .. parent_offsets[q + 1]) (2, 4 or 8).
struct WinslowLevel {
  std::vector<Hex> hexes;
  std::vector<Index> fine;
  std::vector<Index> parent_offsets{0};
  std::vector<Index> parents;
};

// which: the free nodes; the others stay. coarser: levels from the one just
// coarser than `hexes` to the coarsest (empty: sweeps on the mesh alone).
WinslowReport winslow_nodes(const std::vector<Hex>& hexes, const std::vector<Index>& which,
                            const WinslowOptions& options, std::vector<Vec3>& nodes,
                            const std::vector<WinslowLevel>& coarser = {});

}  // namespace femesh

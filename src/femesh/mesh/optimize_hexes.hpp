// Mesh optimization: untangle every hex, then improve the worst ones' shape.
//
// A hex is valid when all 27 Bernstein coefficients of its Jacobian
// determinant are positive (quality/jacobian_bernstein.hpp): det J > 0 in the
// whole element. The optimizer minimises a foldover-free barrier energy
// (mesh/hex_barrier_energy.hpp, after Garanzha et al. 2021: a shape term at
// the 8 corners and the centre, a volume term on the 27 coefficients, both
// divided by chi(det, eps)) over all free node coordinates at once with
// L-BFGS (mesh/minimize_lbfgs.hpp). Being global, it moves whole rows of
// nodes where the node-wise untangle_hexes cannot.
//
//   1. Untangling, if a hex is invalid: passes over the hexes within
//      `untangle_rings` node rings of the invalid ones. The invalid hexes
//      are soft: their energy is regularised by eps, which shrinks between
//      passes by Garanzha et al.'s rule (from the pass's energy decrease and
//      the worst coefficient). Every other hex is behind a wall (+infinity
//      once a coefficient is <= 0), so no pass adds an invalid hex. A region
//      that stops making progress grows, up to max_rings; then it stops.
//   2. Improvement: passes of the nearly pure barrier (eps = barrier_eps),
//      all hexes behind the wall, around the valid hexes whose scaled
//      Jacobian is below `improve_below`; hexes left invalid keep their nodes.
//      After a pass, nodes of any hex that ended below the floor (the worst
//      scaled Jacobian of the valid hexes before it) are put back, and so on
//      until none is: a valid mesh stays valid and its minimum scaled
//      Jacobian never decreases.
// Each phase stops within a work limit (hex evaluations per mesh hex), so a
// mesh folded beyond repair costs time in proportion to its size.
//
// Nodes: fixed[n] != 0 never move (bit for bit); node_on_surface[n] == 1
// slide on `surface` (moves are tangential and every step ends at the exact
// closest point; one that never moves is not touched), or are fixed when
// surface is null; all others are free. Nodes of a valid hex that is flat to
// rounding (a coefficient below flat_below) are held: any move flips it at
// random. Deterministic: bit-identical results at any number of threads.
// Cost per L-BFGS evaluation: O(#hexes of the region whose nodes moved)
// (about 1 us a hex, in parallel) plus one closest-point query per moving
// sliding node. Method, options and figures: docs/optimization.md.
#pragma once

#include <cstdint>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/edge_length_bounds.hpp"
#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

struct OptimizeOptions {
  // Untangling: at most max_passes passes of at most max_iterations L-BFGS
  // iterations each (0 passes: no untangling).
  int max_passes = 20;
  int max_iterations = 100;
  // Hexes within this many node rings of an invalid one take part; the rings
  // double when `stall_passes` passes in a row repair fewer than 1 in 20 of
  // the invalid hexes (or none, when there are fewer than 40), up to
  // max_rings (< 0 for the whole mesh from the start); then untangling stops.
  int untangle_rings = 3;
  int max_rings = 6;
  int stall_passes = 2;
  // Work limits, in energy evaluations of one hex per hex of the mesh (100:
  // as much as 100 evaluations of the whole mesh), so that a mesh folded
  // beyond repair stops in a time proportional to its size.
  double untangle_work = 40;
  double improve_work = 30;
  // ... but never less than this many hex evaluations per phase (about a
  // second): small meshes are cheap, and their folds as stubborn.
  double min_work = 1e6;
  // Improvement: at most improve_passes passes (0: untangle only) of at most
  // improve_iterations iterations over the hexes within improve_rings rings
  // (< 0: the whole mesh) of the valid hexes whose scaled Jacobian is below
  // improve_below.
  int improve_passes = 2;
  int improve_iterations = 100;
  double improve_below = 0.3;
  int improve_rings = 2;
  // On a mesh that is valid when the improvement starts and small enough to
  // be optimized whole (below 20 000 hexes), hexes with more than this many
  // faces on the surface (all four corners with node_on_surface == 1) do not
  // seed the improvement region (they may still be in it, near other seeds).
  // Before a boundary layer: 1. The layer gives every hex at most one face on
  // the surface and the run after it moves their nodes freely, so improving
  // them before it is work the layer undoes. 6: every hex may seed.
  int improve_max_surface_faces = 6;
  // Energy: weight of the volume terms against the shape terms.
  double volume_weight = 0.5;
  // Each hex's target (hex_target_inverse_sizes), in a mesh where 9 in 10 hexes are
  // elongated (an axis at least twice the middle one at the start):
  // for an elongated hex, a box of its axis means (none shorter than the
  // middle, none longer than target_anisotropy times it); for the others,
  // hexes invalid at the start, and in every other mesh, the cube of the
  // mean edge (< 2: always). Against a cube, a perfect 7:1:1 box (--divisions
  // along a long bone) has energy 5.7 against an ideal 1.5, so the optimizer
  // would fight a grid's intended anisotropy everywhere.
  double target_anisotropy = 8.0;
  // Regularisation (relative to h_u h_v h_w) of the valid hexes' barrier: keeps
  // their energy bounded near the wall, which alone keeps them valid.
  double barrier_eps = 1e-3;
  // Nodes of a valid hex with a coefficient below this (h_u h_v h_w) are held:
  // the hex is flat to rounding and any move may flip it at random.
  double flat_below = 1e-8;
  // No line-search step moves a node by more than this times its mean edge,
  // nor by more than wall_margin times its worst valid hex's smallest
  // coefficient (relative to h_u h_v h_w) times its mean edge.
  double max_move = 0.3;
  double wall_margin = 4.0;
  int lbfgs_memory = 8;
  // If set: edges no step may make shorter than their bound (or than they
  // were at a pass's start, if shorter): a wall to the line search like an
  // invalid hex (edge_length_bounds.hpp; the boundary layer's thickness).
  // Node indices of this mesh; it must outlive the call.
  const EdgeLengthBounds* edge_bounds = nullptr;
};

struct OptimizeReport {
  // Hexes not proven valid (a Bernstein coefficient of det J <= 0).
  Index invalid_before = 0;
  Index invalid_after = 0;
  // Verdict's scaled Jacobian (8 corners and the centre), a degenerate hex counted as -1.
  double min_scaled_jacobian_before = 0;
  double min_scaled_jacobian_after = 0;
  double mean_scaled_jacobian_before = 0;
  double mean_scaled_jacobian_after = 0;
  int untangle_passes = 0;
  int improve_passes = 0;
  int iterations = 0;          // L-BFGS steps over all passes
  int evaluations = 0;         // energy evaluations over all passes
  double hex_evaluations = 0;  // their cost: the number of hexes evaluated, summed
  Index max_region_hexes = 0;  // the largest set of hexes a pass worked on
  Index nodes_put_back = 0;    // by improvement passes, where a hex got worse than the floor
  double final_eps = 0;        // eps of the last untangling pass
  double seconds = 0;          // wall time
};

// mesh: nodes move in place. fixed: #N flags, or empty (nothing fixed).
// mesh.node_on_surface: #N or empty. Throws InputError if the sizes disagree
// or a hex names a node out of range.
OptimizeReport optimize_hexes(HexMesh& mesh, const SurfaceConstraint* surface,
                              const std::vector<std::uint8_t>& fixed,
                              const OptimizeOptions& options = {});

}  // namespace femesh

// Quality-guarded smoothing of a hex mesh: a Laplacian move is kept only if it
// does not lower the local minimum scaled Jacobian.
//
// Plain Laplacian smoothing improves most elements and wrecks a few: near a
// concave stretch of the surface it can pull a node past its neighbours. Here
// every free node (Freitag's "smart" Laplacian) tries the move to the mean of
// its hex-edge neighbours (surface nodes: the mean of their neighbours on the
// surface, restricted to the tangent plane and projected back exactly), then
// half of it (or, for a node off the surface whose worst hex is below
// options.search_below, a pattern search for the position that most raises
// it: to and from each neighbour and along the axes, steps of 1/4, 1/16, 1/64
// of its mean edge); a trial is kept only if the worst scaled Jacobian of the
// hexes around the node does not fall and no hex that was proven valid (27
// positive Bernstein coefficients of its Jacobian) stops being so. With
// options.surface_search, surface nodes search as well, in their tangent
// plane and put back on the surface, but only where every hex around them is
// proven valid (next to invalid hexes such moves folded boundary quads over
// each other). So the mesh's
// minimum scaled Jacobian never decreases and a valid mesh stays valid.
//
// Sweeps are Gauss-Seidel by colour (nodes sharing a hex never move together),
// deterministic at any thread count. The scaled Jacobian here is Verdict's
// hex definition: the minimum over the 8 corners of det / (product of the
// three edge lengths).
// Cost: O(sweeps * #free * 8 hexes * 27), parallel.
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/edge_length_bounds.hpp"
#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

struct GuardedSmoothOptions {
  int sweeps = 10;  // 0 disables
  // Nodes off the surface whose worst hex is below this scaled Jacobian try a
  // pattern search instead of the Laplacian move (above); 0: none does.
  double search_below = 0;
  // Only that search: the other nodes stay.
  bool search_only = false;
  // Surface nodes search too (sliding on the surface, in its tangent plane),
  // where every hex around them is proven valid.
  bool surface_search = false;
  // Only where the mesh is poor: the hexes within region_rings node rings of
  // those whose scaled Jacobian is below region_below, as a mesh of their own
  // whose border nodes stay (hex_submesh.hpp). Nodes farther away do not move,
  // so the cost is one pass of checking plus what the poor region costs;
  // nothing below it: one pass. +infinity: every node, the whole mesh.
  double region_below = std::numeric_limits<double>::infinity();
  int region_rings = 2;
  // If set: no trial may make a bounded edge shorter than its bound (or than
  // it was at the start, if shorter; edge_length_bounds.hpp). Node indices
  // of this mesh; it must outlive the call.
  const EdgeLengthBounds* edge_bounds = nullptr;
};

struct GuardedSmoothReport {
  int sweeps = 0;
  Index moves = 0;         // accepted moves, all sweeps
  Index search_moves = 0;  // ... of which by the pattern search
  // Nodes tried, all sweeps: after the first, only those with a node of one
  // of their hexes moved since their last try (the others would stay).
  Index tries = 0;
  double min_scaled_jacobian_before = 0;  // over the mesh
  double min_scaled_jacobian_after = 0;
  Index region_hexes = 0;  // the hexes it worked on (all of them without a region)
};

// Nodes with fixed[n] != 0 stay (fixed may be empty); nodes with
// mesh.node_on_surface[n] slide on `surface` (they stay if it is null).
GuardedSmoothReport guarded_smooth(HexMesh& mesh, const SurfaceConstraint* surface,
                                   const std::vector<std::uint8_t>& fixed,
                                   const GuardedSmoothOptions& options = {});

// Verdict's hex scaled Jacobian of one hex (the minimum corner value, -1 for
// a collapsed corner).
double hex_scaled_jacobian(const std::vector<Vec3>& nodes, const Hex& h);
// Its minimum over the mesh's hexes (in parallel; +inf for no hexes).
double mesh_min_scaled_jacobian(const HexMesh& mesh);

}  // namespace femesh

// The boundary layer's thickness kept: after the stages that move nodes
// freely (the layer's optimization, guarded smoothing, the searches), every
// inner node of the layer (a copy, insert_boundary_layer.hpp) that came
// closer to its outer node than the layer's minimum thickness is moved back
// out to it, along the layer's edge, as far as the mesh allows.
//
// The rule: copy k's target thickness is BoundaryLayer::thickness[k] (a
// fraction of the local element size, set at insertion); its minimum is
// min_fraction of that. A copy below its minimum tries the target, then
// positions a half and a quarter of the way there from where it is, each
// along its own edge, along the surface's inward normal at its node, and
// halfway between, the copy alone or with the interior nodes behind it
// following half or all of its move (behind_follows); of the longest step
// some way admits, the way with the best worst hex is kept. A position is
// admitted only if every hex at the moved nodes stays valid (27 Bernstein
// coefficients of det J positive), none ends below the mesh's worst scaled
// Jacobian before the stage (or below its own, if that was worse), and no
// edge at them gets shorter than the layer's minimum (or than it was): the
// mesh stays valid and its minimum scaled Jacobian never decreases.
// Sweeps repeat while some copy moved. Cost O(B) per sweep plus the hexes
// at the thin copies; no allocation per move.
#pragma once

#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/edge_length_bounds.hpp"
#include "femesh/mesh/insert_boundary_layer.hpp"

namespace femesh {

struct LayerThicknessOptions {
  double min_fraction = 0.8;  // of the target thickness; <= 0: off
  int sweeps = 4;
  // Where the copy alone cannot go back, the interior nodes behind it (its
  // edge neighbours neither on the surface nor copies) follow this fraction
  // of its move, half of it first (<= 0: the copy alone).
  double behind_follows = 1.0;
  // Whether a position may take the hexes at the moved nodes below their
  // worst before the move (down to the mesh's minimum scaled Jacobian), or
  // not at all (the restoration at insertion).
  bool keep_local_worst = false;
  // Restored right after insertion too, before the stages that follow (the
  // centroid placement leaves copies short of their target wherever the
  // block mesh's outer hexes are thin: on the default phalanx 874 of 3018,
  // the thinnest at 0.19 of its target). Off by default: it brought the
  // phalanx and the lunate closer to issue 18's targets, but the femur's
  // stages then ended far below their minimum scaled Jacobian
  // (docs/pipeline.md, "Thickness").
  bool at_insertion = false;
  // The minimum kept during the stages after the layer too (its
  // optimization, guarded smoothing, the searches): no move makes a copy
  // closer to its surface node than min_fraction x its target, or than it
  // is if closer already (layer_edge_bounds, edge_length_bounds.hpp).
  // Off by default: on the shared bones it cut the shortest edges' and edge
  // ratios' extremes but lowered the minimum scaled Jacobian by far more
  // than 0.05 (docs/pipeline.md, "Thickness"); the targets need the node
  // behind the copy to move too.
  bool during_stages = false;
  // ... and the layer's other edges (its hexes' edges on the surface and on
  // its inner face) no shorter than this fraction of their length at the
  // layer's insertion (<= 0: not bounded): sliding surface nodes and their
  // copies otherwise collapse whole edges where a poor hex gains by it.
  double keep_edge_fraction = 0.5;
};

struct LayerThicknessReport {
  Index thin_before = 0;        // copies below their minimum before the stage
  Index thin_after = 0;         // ... and after it
  Index moves = 0;              // positions kept, all sweeps
  double min_ratio_before = 0;  // smallest thickness / target over the copies
  double min_ratio_after = 0;
};

// The layer's edges as bounds the stages keep: each copy and its surface
// node at min_fraction x the copy's target thickness (none where
// min_fraction <= 0), and each edge of a layer hex's surface face and inner
// face at keep_edge_fraction x its length in `mesh` now (call it right after
// insert_boundary_layer). Throws InputError if the layer does not fit the mesh.
EdgeLengthBounds layer_edge_bounds(const HexMesh& mesh, const BoundaryLayer& layer,
                                   const LayerThicknessOptions& options = {});

// layer: what insert_boundary_layer returned for this mesh (its thickness
// filled in). Throws InputError if the layer does not fit the mesh.
LayerThicknessReport restore_layer_thickness(HexMesh& mesh, const BoundaryLayer& layer,
                                             const LayerThicknessOptions& options = {});

}  // namespace femesh

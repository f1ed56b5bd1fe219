// The O-grid edit: a block (or a region of blocks) becomes a core and a layer
// of blocks around it (edit OGrid, edits.hpp).
//
// Why: a single box projected onto a round bone puts a block edge, a 180
// degree fold of the surface grid, wherever the box's edges land, and the
// hexes there are flat by construction. With a layer of blocks around a core,
// the box's edges become seams between two layer blocks, smoothed across like
// any face interior, and the surface has no feature edges left: the topology
// that lets a box fit a round bone (blockMesh users build it by hand: 7 blocks
// for a box, a 5-block butterfly for the cross-section of a prism).
//
// Construction (pillowing the region's boundary): the region is the selected
// blocks (all if none); its boundary faces are faces of exactly one selected
// block, and they get the layer unless they are normal to `axis` (a block
// axis, then those faces are left open: one box becomes the 5-block
// butterfly). Every vertex on a layered face gets an inner copy that every
// selected block uses instead; the copy sits at the block's parametric point
// 0.5 -+ core/2 along each axis whose face at that corner is layered (the
// original 0 or 1 along the others), averaged over the selected blocks at the
// vertex. Each layered face (f0 f1 f2 f3, outward) adds the block
// (f0' f1' f2' f3' f0 f1 f2 f3), so layer blocks have the handedness of the
// block they wrap. The selected blocks keep their ids; layer blocks and inner
// vertices get the next ids (blocks by block id then side, vertices by id).
//
// Seeds: the inner edges are parallel to the outer ones in the layer blocks,
// so they join their chains (the core keeps its divisions); the radial edges
// form new chains with `layer_divisions` elements, by default the layer's mean
// thickness (outer to inner face centre) over the mean element size of the
// layered faces (at least 1).
// Errors: unknown or repeated blocks, core outside (0, 1), axis outside 0..2,
// no face left to layer. Cost: O(B log B) for B blocks.
#pragma once

#include "femesh/blocks/edits.hpp"

namespace femesh {

BlockStructure edit_structure(const BlockStructure& s, const OGrid& e);

}  // namespace femesh

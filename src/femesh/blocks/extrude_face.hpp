// Adding a block on an exterior face (edit ExtrudeFace) and deleting a block
// (edit DeleteBlock); see edits.hpp.
//
// Extrude: the new block's corners 0..3 are the face's vertices in its outward
// order (hex::kFaces), corners 4..7 the same moved `distance` along the face's
// unit normal (Newell's area-weighted normal), so the new block is
// right-handed when the old one is. The new block gets the next block id, its
// 4 new vertices the next vertex ids. Errors: unknown block or side, a face
// shared by two blocks, a distance that is not positive and finite, a
// degenerate face.
//
// Delete: removes the block, the vertices no other block uses and the seeds
// of edges no block uses; trailing empty id slots are dropped, so extruding
// and then deleting the new block gives back the structure exactly.
// Cost: O(B log B) for B blocks.
#pragma once

#include "femesh/blocks/edits.hpp"

namespace femesh {

BlockStructure edit_structure(const BlockStructure& s, const ExtrudeFace& e);
BlockStructure edit_structure(const BlockStructure& s, const DeleteBlock& e);

}  // namespace femesh

// Moving and locking vertices (edits MoveVertex, MoveEdge, MoveFace,
// LockVertex, UnlockVertex; see edits.hpp).
//
// A shared vertex moves every block using it. A locked vertex refuses to move:
// InputError "vertex 12: is locked; unlock it first". The vector or position
// must be finite. Called through apply() (apply_edit.hpp), which also checks
// the result. Cost: O(1) plus the copy of the structure.
#pragma once

#include "femesh/blocks/edits.hpp"

namespace femesh {

BlockStructure edit_structure(const BlockStructure& s, const MoveVertex& e);
BlockStructure edit_structure(const BlockStructure& s, const MoveEdge& e);
BlockStructure edit_structure(const BlockStructure& s, const MoveFace& e);
BlockStructure edit_structure(const BlockStructure& s, const LockVertex& e);
BlockStructure edit_structure(const BlockStructure& s, const UnlockVertex& e);

// Throws InputError naming the block unless side is in 0..5 and the block exists.
void require_face(const BlockStructure& s, const BlockFace& f);

}  // namespace femesh

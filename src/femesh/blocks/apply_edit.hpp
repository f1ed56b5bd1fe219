// Applying an edit: BlockStructure -> BlockStructure, pure.
//
// apply() returns the edited structure, or throws InputError naming the item
// ("block 7: no such block (ids are 0..5)", "vertex 3: is locked") and leaves
// the input untouched (it is const; nothing is shared). After the edit, edges
// without seeds get their chain's (fill_chain_seeds) and the structure is
// checked: an edit that turns a structure without errors into one with errors
// (e.g. a mirror making a face shared by 3 blocks) is refused with the first
// error. Warnings (a distorted block) are allowed.
//
// Cost: O(B log B) for B blocks (one topology and check pass).
#pragma once

#include "femesh/blocks/block_structure.hpp"
#include "femesh/blocks/edits.hpp"

namespace femesh {

BlockStructure apply(const BlockStructure& s, const Edit& edit);

}  // namespace femesh

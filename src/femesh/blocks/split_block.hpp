// Splitting a block, propagated so that no hanging vertex remains (edit
// SplitBlock; see edits.hpp; IA-FEMesh paper Fig. 5).
//
// Algorithm: the 4 edges of the block along the chosen axis are marked divided
// at t; every block using a divided edge is then split along the axis of that
// edge (its own 4 parallel edges divided at the corresponding parameter), and
// so on, breadth first. Each divided edge gets one new vertex (at the
// parameter along the straight edge); each split block keeps its id for its
// lower half (the corner-0 side) and its upper half becomes a new block, new
// ids in ascending order of the split blocks' ids.
//
// Errors: unknown block; neither or both of axis and edge; an edge that is not
// the block's; t outside (0, 1); a structure where one block would be split
// along two axes or one edge at two places (a twisted loop of blocks).
// Cost: O(B log B) for B blocks.
#pragma once

#include "femesh/blocks/edits.hpp"

namespace femesh {

BlockStructure edit_structure(const BlockStructure& s, const SplitBlock& e);

}  // namespace femesh

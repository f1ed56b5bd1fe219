// Setting divisions and grading on edge chains (edits SetDivisions and
// SetGrading; see edits.hpp and edge_chains.hpp).
//
// The target chain is found from an edge, a block axis, or all chains; every
// edge of the chain gets the new value, so neighbouring blocks stay matched.
// By element size, a chain gets ceil(L / size) divisions, L being the mean
// length of its edges. Errors: unknown edge, block or axis; a count < 1 or
// above 1 000 000; a size or ratio that is not positive and finite; neither
// or both of count and size; grading a chain that cannot be directed.
// Cost: O(B log B) for B blocks.
#pragma once

#include "femesh/blocks/edits.hpp"

namespace femesh {

BlockStructure edit_structure(const BlockStructure& s, const SetDivisions& e);
BlockStructure edit_structure(const BlockStructure& s, const SetGrading& e);

}  // namespace femesh

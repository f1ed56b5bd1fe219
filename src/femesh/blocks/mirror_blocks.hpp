// Mirroring blocks about a plane, merging vertices on the plane (edit Mirror;
// see edits.hpp).
//
// Each selected block gets a mirror image. A mirrored vertex within the
// tolerance of an existing vertex (nearest first) is that vertex, so images of
// vertices on the plane are the originals and the two halves share faces;
// other images are new vertices (ascending order of their originals' ids,
// keeping the lock flag). Mirroring flips handedness, so a mirrored block
// lists its corners with u reversed (corner order 1,0,3,2,5,4,7,6), which is
// right-handed again. Seeds are copied edge by edge (grading turned to the new
// edge's direction); shared edges keep theirs.
//
// Errors: unknown or repeated block, a normal that is zero or not finite, a
// negative tolerance. A mirror producing a face shared by three blocks is
// refused by apply()'s check. Cost: O(V + B log B) (vertices hashed on a grid
// of the tolerance's size).
#pragma once

#include "femesh/blocks/edits.hpp"

namespace femesh {

BlockStructure edit_structure(const BlockStructure& s, const Mirror& e);

}  // namespace femesh

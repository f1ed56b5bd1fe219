// The automatic building block: one hexahedral block around a surface.
//
// Axis-aligned: the surface's bounding box. Oriented: the box aligned with the
// surface's principal axes (eigenvectors of the area-weighted second moment of
// the triangles, exact for flat triangles), ordered longest extent first is NOT
// imposed: axes keep the order closest to x, y, z so a near-aligned bone gets a
// near-aligned block. Padding (surface units) is added on every side.
//
// The default, `tighter`, takes whichever of the two boxes has the smaller
// volume, the oriented one only if it is at least kTighterBy smaller: a bone
// lying obliquely in the scanner's frame gets the box along its own axes, and
// a shape whose principal axes are ill-defined (a sphere, a cube: equal
// moments, arbitrary eigenvectors) keeps the reproducible axis-aligned one.
// Why volume: the tighter box's faces lie closer to the surface, so its nodes
// travel less to reach it and its hexes are less sheared (the phalanx's
// oriented box is 0.61 of its bounding box; its default mesh's minimum scaled
// Jacobian 0.017 -> 0.60, docs/benchmarks.md).
//
// The block is right-handed (block_orientation > 0). Cost: O(#T).
#pragma once

#include "femesh/blocks/block_corners.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

enum class BlockAlignment {
  tighter,    // the smaller of the two boxes below (the default)
  axes,       // x, y, z: the bounding box
  principal,  // the surface's principal axes
};

// The oriented box must be this much smaller (relative volume) to be taken.
inline constexpr double kTighterBy = 0.02;

struct FitBlockOptions {
  BlockAlignment alignment = BlockAlignment::tighter;
  double padding = 0.0;  // distance added on each side, in surface units (>= 0)
};

// "tighter", "axes", "principal".
const char* alignment_name(BlockAlignment a);

struct FittedBlock {
  BlockAlignment alignment = BlockAlignment::axes;  // axes or principal: the one taken
  BlockCorners corners;
  Mat3 axes;    // columns: the block's u, v, w directions (identity if axis-aligned)
  Vec3 extent;  // side lengths along u, v, w
};

// Throws InputError if the surface has no triangles or the padding is negative.
FittedBlock fit_block(const TriangleSurface& surface, const FitBlockOptions& options = {});

}  // namespace femesh

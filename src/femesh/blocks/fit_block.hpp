// The automatic building block: one hexahedral block around a surface.
//
// Axis-aligned: the surface's bounding box. Oriented: the box aligned with the
// surface's principal axes (eigenvectors of the area-weighted second moment of
// the triangles, exact for flat triangles), ordered longest extent first is NOT
// imposed: axes keep the order closest to x, y, z so a near-aligned bone gets a
// near-aligned block. Padding (surface units) is added on every side.
//
// The block is right-handed (block_orientation > 0). Cost: O(#T).
#pragma once

#include "femesh/blocks/block_corners.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct FitBlockOptions {
  bool oriented = false;  // align with principal axes instead of x, y, z
  double padding = 0.0;   // distance added on each side, in surface units (>= 0)
};

struct FittedBlock {
  BlockCorners corners;
  Mat3 axes;    // columns: the block's u, v, w directions (identity if axis-aligned)
  Vec3 extent;  // side lengths along u, v, w
};

// Throws InputError if the surface has no triangles or the padding is negative.
FittedBlock fit_block(const TriangleSurface& surface, const FitBlockOptions& options = {});

}  // namespace femesh

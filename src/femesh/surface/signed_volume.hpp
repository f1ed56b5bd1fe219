// The signed volume a triangle surface encloses (divergence theorem).
//
// Input: a surface (#P points, #T triangles), any units; result in units^3.
// Positive when a closed surface's triangles are counter-clockwise seen from
// outside (normals outward), negative when inside-out. Meaningful only for a
// closed, consistently oriented surface. Summed about the bounding-box centre,
// so a surface far from the origin loses no precision. Complexity O(#T).
#pragma once

#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

double signed_volume(const TriangleSurface& surface);

}  // namespace femesh

// Turning a consistently oriented closed surface outward.
//
// Flips every triangle (swaps its last two corners) when the signed volume is
// negative, i.e. the normals point inwards. Returns whether it flipped. The
// surface should be closed and consistently oriented (see diagnose_surface);
// otherwise the sign, and so the result, means little. Complexity O(#T).
#pragma once

#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

bool orient_outward(TriangleSurface& surface);

}  // namespace femesh

// An open surface's holes closed: each boundary loop (a chain of edges used by
// one triangle) gets a fan of triangles from its centroid, wound against the
// loop's triangles so the result is consistently oriented. What the grid
// method meshes for an open surface (a bone cut at the scan's end, a missing
// triangle): its inside test and projection need a closed one. Loops are
// followed from vertex to vertex; a vertex on several loops (a pinch) is
// left as it is. Returns the number of loops capped. Cost: O(#T + #P).
#pragma once

#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

Index cap_holes(TriangleSurface& surface);

}  // namespace femesh

// Moving nodes onto the surface by exact closest-point projection.
//
// For every node index in `which`, nodes[n] becomes the closest point of the
// surface (on its triangles, not its vertices). Returns the largest distance a
// node moved. Cost: O(#which log #T), parallel.
#pragma once

#include <vector>

#include "femesh/surface/closest_point_index.hpp"

namespace femesh {

double project_nodes(const ClosestPointIndex& surface, const std::vector<Index>& which,
                     std::vector<Vec3>& nodes);

}  // namespace femesh

// Moving nodes onto the surface: by exact closest-point projection, or along
// given lines.
//
// project_nodes: for every node index in `which`, nodes[n] becomes the
// closest point of the surface (on its triangles, not its vertices). Returns
// the largest distance a node moved. Cost: O(#which log #T), parallel.
//
// project_nodes_along: every node n = which[s] moves to the crossing of the
// segment from nodes[n] to towards[s] that is nearest to nodes[n] (ray
// casting, ray_surface_index.hpp), snapped to the exact closest point of the
// crossing's triangle; where the segment does not cross the surface, to the
// closest point. Why: closest-point projection sends all the nodes that face a
// convex stretch of the surface to the few triangles nearest to them (the
// normal cone of the stretch), so a block's corner region collapses onto a
// point and its hexes go flat; along the lines of the grid (an O-grid's
// radial lines, from the core out) the nodes keep their layout, as the
// gnomonic map of a cube onto a sphere does. Returns how many nodes fell back
// to the closest point. Cost: O(#which log #T), parallel.
#pragma once

#include <vector>

#include "femesh/mesh/ray_surface_index.hpp"
#include "femesh/surface/closest_point_index.hpp"

namespace femesh {

double project_nodes(const ClosestPointIndex& surface, const std::vector<Index>& which,
                     std::vector<Vec3>& nodes);

Index project_nodes_along(const RaySurfaceIndex& rays, const ClosestPointIndex& surface,
                          const std::vector<Index>& which, const std::vector<Vec3>& towards,
                          std::vector<Vec3>& nodes);

}  // namespace femesh

// Even spacing of the nodes along a block edge that lies on the surface.
//
// The chain's end nodes stay; every other node moves to equal arc length along
// the chain's polyline and back onto the surface (closest point), `passes`
// times (each pass shortens the polyline's detours, so a few suffice).
// Closest-point projection of a straight block edge crowds its nodes where the
// surface turns away; this spreads them out without leaving the edge's curve.
// Cost: O(passes * #chain log #T).
#pragma once

#include <vector>

#include "femesh/surface/closest_point_index.hpp"

namespace femesh {

void equalize_edge_chain(const ClosestPointIndex& surface, const std::vector<Index>& chain,
                         int passes, std::vector<Vec3>& nodes);

}  // namespace femesh

// A total force spread over the nodes of a set, as concentrated nodal forces.
//
// equal: every node gets total / #nodes.
// area:  node i gets total * A_i / sum A, A_i its tributary boundary area: a
//        quarter of the area of each boundary face of the part it is a corner
//        of (for 20-node elements an eighth of each boundary face it is one of
//        the 8 nodes of: a lumped, not a consistent, distribution). A face's
//        area is the length of its vector area, half the cross product of its
//        diagonals (exact for a planar face).
//        Every node of the set must be on the part's boundary: a node inside
//        would get no force, which is never what a total "over a surface"
//        means, so it is refused (select with surface_only).
// The forces sum to `total` to rounding: one node (the heaviest) takes the
// total minus the sum of the others.
// Input: `nodes` model node ids of part `part`, sorted, non-empty.
// Output: NodalForces with nodes = `nodes` and one force each (name and
// node_set left for the caller).
// Errors (InputError, where = `where`): an empty set; with area, a node not on
// the boundary (naming its 1-based part-local id and how many there are), or a
// zero total area.
// Cost: O(#boundary faces + #nodes).
#pragma once

#include <string>
#include <vector>

#include "femesh/model/model_definition.hpp"
#include "femesh/model/part_topology.hpp"

namespace femesh {

NodalForces distribute_force(const Vec3& total, const std::vector<Index>& nodes,
                             ForceDistribution distribution, const FeModel& model,
                             const PartTopology& part, const std::string& where);

// The tributary boundary area of every part-local node (0 off the boundary).
std::vector<double> tributary_areas(const FeModel& model, const PartTopology& part);

}  // namespace femesh

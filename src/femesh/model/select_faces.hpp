// Surfaces of a meshed part: element faces on its boundary, by rule.
//
// surface_rule::BlockFace: the element faces lying on an exterior face of a
// building block (for each hex of MultiblockMesh's exterior face, its one face
// whose 4 corners are all nodes of the block face). surface_rule::Box: the
// part's boundary faces whose nodes (corners, and mid-edge nodes of 20-node
// elements) all lie in the box, bounds included.
// Output: model element faces, sorted by (element, face), unique.
// Errors (InputError, where = `where`, the caller's name of the rule): a block
// face that is not an exterior face of the part's blocks; an empty selection.
// Cost: O(#boundary faces) for a box, O(#hexes on the face) for a block face.
#pragma once

#include <string>
#include <vector>

#include "femesh/model/model_definition.hpp"
#include "femesh/model/part_topology.hpp"

namespace femesh {

std::vector<ElementFace> block_face_element_faces(const FeModel& model, const PartTopology& part,
                                                  const BlockFaceRef& face,
                                                  const std::string& where);

std::vector<ElementFace> select_faces(const SurfaceRule& rule, const FeModel& model,
                                      const PartTopology& part, const std::string& where);

// Is p inside the box [min, max] (bounds included)?
inline bool in_box(const Vec3& p, const Point3& min, const Point3& max) {
  for (int a = 0; a < 3; ++a)
    if (!(p[a] >= min[a] && p[a] <= max[a])) return false;
  return true;
}

}  // namespace femesh

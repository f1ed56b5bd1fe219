// One part of an FeModel as the selections see it: its boundary and its
// building blocks' exterior faces.
//
// The boundary is the part's element faces that no other element of the part
// shares (boundary_element_faces on the elements' corners), and the nodes on
// them (for a 20-node element, a boundary face's 4 mid-edge nodes too).
// Exterior block faces come from meshing (MultiblockMesh::exterior_faces):
// their hexes and nodes are part-local indices of the HexMesh, which are the
// part's local element and node indices (add_part keeps the mesh's order and
// appends mid-edge nodes after the corners).
// Cost: O(#E log #E) to build.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "femesh/mesh/generate_multiblock_mesh.hpp"
#include "femesh/model/fe_model.hpp"

namespace femesh {

struct PartTopology {
  Index part = 0;                                 // index into FeModel::parts
  std::vector<ElementFace> boundary_faces;        // model element ids, sorted
  std::vector<std::uint8_t> node_on_boundary;     // per part-local node
  std::vector<ExteriorBlockFace> exterior_faces;  // part-local hexes and nodes
};

PartTopology part_topology(const FeModel& model, Index part,
                           std::vector<ExteriorBlockFace> exterior_faces);

// The model node ids of face `face` (0..5 = S1..S6) of the part's local element
// `element`: 4 corners (outward cycle, element_faces.hpp), then for a 20-node
// element the 4 mid-edge nodes; returns how many (4 or 8).
int element_face_nodes(const FePart& part, Index element, int face, std::array<Index, 8>& nodes);

// The exterior block face (block, side) of the part's meshing, or nullptr.
const ExteriorBlockFace* find_exterior_face(const PartTopology& t, std::int32_t block, int side);

}  // namespace femesh

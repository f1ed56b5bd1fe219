// See part_topology.hpp.
#include "femesh/model/part_topology.hpp"

#include "femesh/core/element_faces.hpp"

namespace femesh {

int element_face_nodes(const FePart& part, Index element, int face, std::array<Index, 8>& nodes) {
  const int npe = nodes_per_element(part.element_type);
  const Index* e = part.connectivity.data() + static_cast<size_t>(element) * npe;
  for (int i = 0; i < 4; ++i) nodes[i] = e[kFaceCorners[face][i]];
  if (npe == 8) return 4;
  for (int i = 0; i < 4; ++i) nodes[4 + i] = e[kFaceMidEdges[face][i]];
  return 8;
}

PartTopology part_topology(const FeModel& model, Index part,
                           std::vector<ExteriorBlockFace> exterior_faces) {
  const FePart& p = model.parts[part];
  const int npe = nodes_per_element(p.element_type);
  std::vector<Hex> corners(p.num_elements);
  for (Index e = 0; e < p.num_elements; ++e) {
    for (int c = 0; c < 8; ++c) corners[e][c] = p.connectivity[static_cast<size_t>(e) * npe + c];
  }
  PartTopology t;
  t.part = part;
  t.boundary_faces = boundary_element_faces(corners, p.first_element);
  t.node_on_boundary.assign(p.num_nodes, 0);
  std::array<Index, 8> nodes{};
  for (const ElementFace& f : t.boundary_faces) {
    const int n = element_face_nodes(p, f.element - p.first_element, f.face, nodes);
    for (int i = 0; i < n; ++i) t.node_on_boundary[nodes[i] - p.first_node] = 1;
  }
  t.exterior_faces = std::move(exterior_faces);
  return t;
}

const ExteriorBlockFace* find_exterior_face(const PartTopology& t, std::int32_t block, int side) {
  for (const ExteriorBlockFace& f : t.exterior_faces)
    if (f.block.value == block && f.side == side) return &f;
  return nullptr;
}

}  // namespace femesh

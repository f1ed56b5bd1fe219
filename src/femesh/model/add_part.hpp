// Appending a hex mesh to an FE model as one part.
//
// The part's nodes follow the model's nodes (node offset = the model's node
// count) and its elements the model's elements, so that earlier parts' ids
// never change. For C3D20 / C3D20R the mesh's corners are followed by one
// mid-edge node per unique edge (mesh/quadratic_hexes.hpp), on the surface
// where the edge is on the boundary and a surface is given.
// With whole_part_sets (the default) the part gets, named after it:
//   node set    <name>_nodes           every node of the part
//   element set <name>_elements        every element (a solid section needs one)
//   node set    <name>_surface_nodes   the nodes on the input surface (the
//                                      mesh's node_on_surface, plus the mid-edge
//                                      nodes between two of them), if any
//   surface     <name>_boundary        every boundary face (element faces no
//                                      other element shares)
// Input: model (any), mesh (valid indices; node_on_surface #N or empty).
// Throws InputError naming the part for an invalid or repeated part name, an
// empty mesh, a node index out of range, mismatched provenance sizes, or a
// set name already in the model; the model is unchanged then.
// Cost: O(#N + #H log #H).
#pragma once

#include <string>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/quadratic_hexes.hpp"
#include "femesh/mesh/surface_constraint.hpp"
#include "femesh/model/fe_model.hpp"

namespace femesh {

struct AddPartOptions {
  std::string name = "part";  // letters, digits and '_', starting with a letter
  ElementType element_type = ElementType::C3D8;
  // C3D20 / C3D20R only: the surface the boundary mid-edge nodes go onto
  // (null: straight midpoints).
  const SurfaceConstraint* surface = nullptr;
  QuadraticHexOptions quadratic{};
  bool whole_part_sets = true;
};

struct AddedPart {
  Index part = 0;            // index into model.parts
  QuadraticHexes quadratic;  // counts of the mid-edge nodes (edge_nodes moved out: empty)
};

AddedPart add_part(FeModel& model, const HexMesh& mesh, const AddPartOptions& options = {});

// The node set / element set of every node / element of model.parts[part],
// and its boundary faces, named `name`. O(#N) / O(#H) / O(#H log #H).
NodeSet part_node_set(const FeModel& model, Index part, std::string name);
ElementSet part_element_set(const FeModel& model, Index part, std::string name);
FeSurface part_boundary_surface(const FeModel& model, Index part, std::string name);

// True for names of letters, digits and '_' starting with a letter.
bool is_valid_model_name(const std::string& name);

}  // namespace femesh

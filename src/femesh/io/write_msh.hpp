// Writing an FE model as a Gmsh mesh file, format 4.1 (ASCII), atomically.
//
// Gmsh groups elements by entity and names them by physical group, so:
//   $PhysicalNames  one 3-D group per element set, one 2-D group per surface,
//                   one 0-D group per node set, named as in the model
//   $Entities       volumes: one per part and combination of element sets its
//                   elements belong to (the groups of those sets); surfaces
//                   and points likewise per part / combination of surfaces
//                   or node sets holding a face or node, so that no face or
//                   node is written twice (Gmsh rejects duplicate elements).
//                   Bounding boxes are the model's; no boundary entities.
//   $Nodes          every part's nodes in one block on the part's first
//                   volume, tags = model ids (1-based)
//   $Elements       the volumes' hexahedra (type 5, or 17 for 20-node, in
//                   Gmsh's hex20 order), tags = model element ids; then each
//                   surface face once as a quadrangle (3, or 16 with
//                   mid-edges), then each set node once as a 1-node point (15)
// meshio reads the element and face groups as cell_sets and the node sets as
// cell_sets of vertex cells; `gmsh -check` accepts the file.
//
// Input: a model passing check_fe_model. Throws InputError naming `path` for a
// bad model or a failed write; no file is left behind then.
// Cost: O(model size + #E * #element sets / 64 log #E), formatted in parallel.
#pragma once

#include <filesystem>

#include "femesh/model/fe_model.hpp"

namespace femesh {

void write_msh(const std::filesystem::path& path, const FeModel& model);

}  // namespace femesh

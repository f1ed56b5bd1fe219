// The model definition's sets of one part evaluated on its built mesh, as the
// page draws them (GET /api/sets).
//
// The part alone is evaluated (evaluate_model with item_errors: a set whose
// selection fails is reported, the others still shown), as 8-node hexes, so
// node indices are those of the mesh buffer (mesh_buffers.hpp). Boundaries
// and steps are left out: they select nothing. The reserved whole-part sets
// (nodes, surface_nodes, elements, boundary) are not listed.
// JSON: {"node_sets": [{"name", "rule", "count", "nodes": [0-based]}],
//        "element_sets": [{"name", "rule", "count", "hexes": [0-based]}],
//        "surfaces": [{"name", "rule", "count", "faces": [hex, S, hex, S, ...],
//                      "quads": [n0, n1, n2, n3, ...]}],
//        "errors": [{"kind", "name", "message"}]}
// S is the Abaqus face label 1..6 (model/element_faces.hpp); quads are the
// faces' corner nodes, counter-clockwise seen from outside.
// Cost: that of evaluate_model on the part, O(#N + #H log #H) plus selections.
#pragma once

#include <nlohmann/json.hpp>

#include "femesh/project/project_json.hpp"
#include "femesh/project/build_project.hpp"

namespace femesh {

nlohmann::json evaluated_sets_json(const ProjectFile& project, Index part,
                                   const MeshingResult& build);

}  // namespace femesh

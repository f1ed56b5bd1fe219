// The project file's meshing options given as keywords: femesh.mesh(**options)
// in Python, which takes the same keys as a project's "meshing" object.
//
// meshing_options_from_keywords reads {"smooth": 50, "boundary_layer": false,
// ...} by the one parser of those keys (project_meshing_options,
// build_project.hpp), so a wrong name or value is refused with the same
// reason and the list of valid keys; only the place is named as a keyword:
// InputError("smoth", "unknown meshing option; valid: smooth, ...") rather
// than "#/meshing/smoth".
#pragma once

#include <nlohmann/json.hpp>

#include "femesh/mesh/mesh_block_structure.hpp"

namespace femesh {

MeshingOptions meshing_options_from_keywords(const nlohmann::json& keywords);

}  // namespace femesh

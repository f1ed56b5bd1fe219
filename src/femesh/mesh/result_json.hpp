// The JSON summary of a meshing job (the --json output of `femesh mesh`/`demo`):
// surface diagnosis, block, divisions, counts, quality summary, warnings.
#pragma once

#include <nlohmann/json.hpp>

#include "femesh/mesh/mesh_surface.hpp"

namespace femesh {

nlohmann::json result_json(const MeshSurfaceResult& r);

}  // namespace femesh

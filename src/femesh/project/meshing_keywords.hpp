// The options table's rows given as keywords: femesh.mesh(**options) and
// femesh.Project.new(**options) in Python.
//
// apply_meshing_keywords applies {"smooth": 50, "element_size": 1.5, ...} by
// the one options table (meshing_option_table.hpp), so a wrong name or value
// is refused with the table's reason and its list of valid keys; only the
// place is named as a keyword: InputError("smoth", "unknown meshing option;
// valid: divisions, element_size, ...") rather than "--smoth" or
// "#/meshing/smoth".
#pragma once

#include <nlohmann/json.hpp>
#include <span>

#include "femesh/project/meshing_option_table.hpp"

namespace femesh {

void apply_meshing_keywords(const nlohmann::json& keywords, MeshSurfaceOptions& options,
                            std::span<const OptionScope> scopes = kAllScopes);

}  // namespace femesh

// What `femesh project show --json` prints, and what the editor's server will
// send: a project's block structure with everything derived from it.
//
// describe_block_structure: vertices (id, position, locked), blocks (id, its 8
// vertex ids, divisions along u, v, w), faces of every block (block, side,
// outward vertex order, the neighbouring block or null when exterior), edge
// chains (a representative edge, divisions, grading, number of edges,
// orientable), the validity check's diagnostics, and the hex count.
// describe_project adds the project's surface, scale, meshing options and
// history position (of the first part), every part (name, surface, scale,
// element type, blocks, hexes) and the model definition (model/model_json.hpp). Ids are the stable
// ids edits take.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "femesh/blocks/check_block_structure.hpp"
#include "femesh/project/project_json.hpp"

namespace femesh {

nlohmann::json to_json(const std::vector<Diagnostic>& diagnostics);

nlohmann::json describe_block_structure(const BlockStructure& s);

nlohmann::json describe_project(const ProjectFile& p);

}  // namespace femesh

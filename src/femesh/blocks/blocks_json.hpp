// JSON of block structures, edits and histories (schema: docs/project_file.md).
//
// to_json writes; the *_from_json functions read and validate, throwing
// InputError whose where() is the JSON pointer of the bad field ("#/blocks/3/
// vertices", "#/type") and whose reason says what is expected (listing the
// valid edit types for an unknown "type"). `pointer` is the location of `j`
// within a larger document ("" = the root), so errors point into the file.
//
// Round trip: X_from_json(to_json(x)) == x for every structure, edit and
// history (doubles are written with 17 significant digits).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "femesh/blocks/edits.hpp"
#include "femesh/blocks/history.hpp"

namespace femesh {

nlohmann::json to_json(const BlockStructure& s);
BlockStructure block_structure_from_json(const nlohmann::json& j, const std::string& pointer = "");

// {"type": "split_block", "block": 3, "edge": [1, 2], "t": 0.5}, ...
nlohmann::json to_json(const Edit& e);
Edit edit_from_json(const nlohmann::json& j, const std::string& pointer = "");

// {"cursor": k, "states": [structure, ...], "steps": [{"edits": [...], "gesture": "..."}]}
nlohmann::json to_json(const History& h);
History history_from_json(const nlohmann::json& j, const std::string& pointer = "");

}  // namespace femesh

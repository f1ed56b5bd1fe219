// The model definition as JSON: the "model" object of a project file
// (docs/model.md has the schema and examples).
//
// to_json writes every item with its rule under one key ("box", "block_face",
// "sphere", "nearest", "ids", "union", "difference" for node sets; "blocks",
// "box", "material" for element sets; "block_face", "box" for surfaces);
// defaults are written too, so a file shows what it means. "part" is written
// only when not "" (the first part).
// model_definition_from_json refuses a missing or mistyped field, a rule with
// no or two rule keys, and unknown keys, throwing InputError whose where() is
// "<where>#<pointer>/node_sets/2/box/min" (the JSON pointer of the bad field).
// It checks shapes only; check_model_definition checks names and values.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "femesh/model/model_definition.hpp"

namespace femesh {

nlohmann::json to_json(const ModelDefinition& model);

// where: the source (a file path) or ""; pointer: the JSON pointer of `j` in it.
ModelDefinition model_definition_from_json(const nlohmann::json& j, const std::string& where = "",
                                           const std::string& pointer = "");

// JSON of single items, for --json summaries of the CLI.
nlohmann::json to_json(const NodeSetDef& s);
nlohmann::json to_json(const ElementSetDef& s);
nlohmann::json to_json(const SurfaceDef& s);
nlohmann::json to_json(const MaterialDef& m);
nlohmann::json to_json(const SectionDef& s);
nlohmann::json to_json(const BoundaryDef& b);
nlohmann::json to_json(const ForceDef& f);
nlohmann::json to_json(const PressureDef& p);
nlohmann::json to_json(const StepDef& s);

}  // namespace femesh

// See evaluated_sets.hpp.
#include "femesh/server/evaluated_sets.hpp"

#include "femesh/model/check_model_definition.hpp"
#include "femesh/core/element_faces.hpp"
#include "femesh/model/evaluate_model.hpp"
#include "femesh/model/model_json.hpp"

namespace femesh {

namespace {

using json = nlohmann::json;

// The definition's items of one part, without boundaries and steps.
ModelDefinition sets_of_part(const ModelDefinition& m, const std::string& part,
                             const std::vector<std::string>& parts) {
  ModelDefinition out;
  auto mine = [&](const std::string& p) { return resolved_part(p, parts) == part; };
  for (const auto& d : m.node_sets)
    if (mine(d.part)) out.node_sets.push_back(d);
  for (const auto& d : m.element_sets)
    if (mine(d.part)) out.element_sets.push_back(d);
  for (const auto& d : m.surfaces)
    if (mine(d.part)) out.surfaces.push_back(d);
  for (const auto& d : m.sections)
    if (mine(d.part)) out.sections.push_back(d);
  out.materials = m.materials;
  return out;
}

// The rule of the item named `name` in the JSON of the definition's `list`.
json rule_of(const json& definition, const char* list, const std::string& name) {
  if (!definition.contains(list)) return nullptr;
  for (const json& item : definition[list]) {
    if (item.value("name", "") != name) continue;
    json rule = item;
    rule.erase("name");
    rule.erase("part");
    return rule;
  }
  return nullptr;
}

json ids_json(const std::vector<Index>& ids, Index first) {
  json a = json::array();
  for (Index i : ids) a.push_back(i - first);
  return a;
}

}  // namespace

json evaluated_sets_json(const ProjectFile& project, Index part, const MeshingResult& build) {
  const std::string& name = project.part(part).name;
  const std::vector<std::string> parts = project.part_names();
  const ModelDefinition def = sets_of_part(project.model, name, parts);
  std::vector<ItemError> errors;
  EvaluateOptions options;
  options.all_parts = parts;
  options.item_errors = &errors;
  MeshedPart meshed;
  meshed.name = name;
  meshed.mesh = &build.mesh;
  meshed.exterior_faces = build.exterior_faces;
  const FeModel model = evaluate_model({meshed}, def, options);
  const json definition = to_json(def);
  const FePart& fp = model.parts.front();
  const std::string prefix = name + "_";
  auto local = [&](const std::string& full) { return full.substr(prefix.size()); };
  auto reserved = [](const std::string& n) {
    return n == kPartNodesSet || n == kPartSurfaceNodesSet || n == kPartElementsSet ||
           n == kPartBoundarySurface;
  };

  json out = {{"node_sets", json::array()},
              {"element_sets", json::array()},
              {"surfaces", json::array()},
              {"errors", json::array()}};
  for (const NodeSet& s : model.node_sets) {
    const std::string n = local(s.name);
    if (reserved(n)) continue;
    out["node_sets"].push_back({{"name", n},
                                {"rule", rule_of(definition, "node_sets", n)},
                                {"count", s.nodes.size()},
                                {"nodes", ids_json(s.nodes, fp.first_node)}});
  }
  for (const ElementSet& s : model.element_sets) {
    const std::string n = local(s.name);
    if (reserved(n)) continue;
    out["element_sets"].push_back({{"name", n},
                                   {"rule", rule_of(definition, "element_sets", n)},
                                   {"count", s.elements.size()},
                                   {"hexes", ids_json(s.elements, fp.first_element)}});
  }
  for (const FeSurface& s : model.surfaces) {
    const std::string n = local(s.name);
    if (reserved(n)) continue;
    json faces = json::array(), quads = json::array();
    for (const ElementFace& f : s.faces) {
      const Index h = f.element - fp.first_element;
      faces.push_back(h);
      faces.push_back(f.face + 1);
      for (int c : kFaceCorners[f.face]) quads.push_back(build.mesh.hexes[h][c]);
    }
    out["surfaces"].push_back({{"name", n},
                               {"rule", rule_of(definition, "surfaces", n)},
                               {"count", s.faces.size()},
                               {"faces", std::move(faces)},
                               {"quads", std::move(quads)}});
  }
  for (const ItemError& e : errors) {
    out["errors"].push_back({{"kind", e.kind}, {"name", e.name}, {"message", e.message}});
  }
  return out;
}

}  // namespace femesh

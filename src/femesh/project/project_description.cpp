#include "femesh/project/project_description.hpp"

#include "femesh/blocks/block_topology.hpp"
#include "femesh/blocks/edge_chains.hpp"
#include "femesh/model/check_fe_model.hpp"
#include "femesh/model/model_json.hpp"

namespace femesh {
namespace {

nlohmann::json vec_json(const Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

nlohmann::json to_json(const std::vector<Diagnostic>& diagnostics) {
  nlohmann::json j = nlohmann::json::array();
  for (const Diagnostic& d : diagnostics) {
    j.push_back({{"severity", d.severity == Severity::error ? "error" : "warning"},
                 {"item", d.item},
                 {"message", d.message}});
  }
  return j;
}

nlohmann::json describe_block_structure(const BlockStructure& s) {
  nlohmann::json j;
  nlohmann::json vs = nlohmann::json::array();
  for (VertexId id : s.vertex_ids()) {
    const Vertex& v = s.vertex(id);
    vs.push_back({{"id", id.value}, {"position", vec_json(v.position)}, {"locked", v.locked}});
  }
  j["vertices"] = vs;

  const std::vector<Diagnostic> diagnostics = check_block_structure(s);
  nlohmann::json bs = nlohmann::json::array();
  for (BlockId id : s.block_ids()) {
    nlohmann::json ids = nlohmann::json::array();
    for (VertexId v : s.block(id).vertices) ids.push_back(v.value);
    const BlockSeeds seeds = block_seeds(s, id);
    bs.push_back({{"id", id.value},
                  {"vertices", ids},
                  {"divisions", {seeds.divisions[0], seeds.divisions[1], seeds.divisions[2]}}});
  }
  j["blocks"] = bs;

  // Faces by block and side (the address edits take), with the block across.
  nlohmann::json fs = nlohmann::json::array();
  const BlockTopology topo = block_topology(s);
  for (BlockId id : s.block_ids()) {
    const Block& b = s.block(id);
    for (int side = 0; side < 6; ++side) {
      nlohmann::json ids = nlohmann::json::array();
      for (VertexId v : face_vertices(b, side)) ids.push_back(v.value);
      nlohmann::json neighbours = nlohmann::json::array();
      const auto it = topo.face_index.find(face_key(b, side));
      if (it != topo.face_index.end()) {
        for (const BlockFace& other : topo.faces[it->second].uses)
          if (other.block != id) neighbours.push_back(other.block.value);
      }
      fs.push_back({{"block", id.value},
                    {"side", side},
                    {"vertices", ids},
                    {"exterior", neighbours.empty()},
                    {"neighbours", neighbours}});
    }
  }
  j["faces"] = fs;

  nlohmann::json cs = nlohmann::json::array();
  for (const EdgeChain& c : edge_chains(s).chains) {
    const EdgeKey e = c.edges.front().edge;
    const auto it = s.seeds.find(e);
    const EdgeSeed seed = it == s.seeds.end() ? EdgeSeed{0, 1.0} : it->second;
    cs.push_back({{"edge", {e.a.value, e.b.value}},
                  {"divisions", seed.divisions},
                  {"grading", seed.grading},
                  {"num_edges", c.edges.size()},
                  {"orientable", c.orientable}});
  }
  j["chains"] = cs;
  j["diagnostics"] = to_json(diagnostics);
  j["valid"] = is_valid(diagnostics);
  j["hexes"] = num_hexes(s);
  return j;
}

nlohmann::json describe_project(const ProjectFile& p) {
  nlohmann::json j;
  j["surface"] = p.surface ? nlohmann::json(*p.surface) : nlohmann::json(nullptr);
  j["scale"] = p.scale;
  j["meshing"] = p.meshing;
  j.update(describe_block_structure(p.blocks()));
  j["history"] = {{"cursor", p.history.cursor()},
                  {"num_states", p.history.states().size()},
                  {"can_undo", p.history.can_undo()},
                  {"can_redo", p.history.can_redo()}};
  // Every part (the fields above describe the first), and the model definition.
  nlohmann::json parts = nlohmann::json::array();
  for (Index i = 0; i < p.num_parts(); ++i) {
    const ProjectPart& part = p.part(i);
    parts.push_back({{"name", part.name},
                     {"surface", part.surface ? nlohmann::json(*part.surface) : nlohmann::json()},
                     {"scale", part.scale},
                     {"element_type", element_type_name(part.element_type)},
                     {"blocks", part.blocks().num_blocks()},
                     {"hexes", num_hexes(part.blocks())},
                     {"materials", part.materials}});
  }
  j["parts"] = parts;
  j["model"] = to_json(p.model);
  return j;
}

}  // namespace femesh

// See blocks_json.hpp.
#include "femesh/blocks/blocks_json.hpp"

#include <algorithm>
#include <cmath>
#include <initializer_list>
#include <map>
#include <set>
#include <vector>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

using nlohmann::json;

// Ids are stored in vectors indexed by id: bound them so that a malformed file
// cannot ask for a huge allocation.
constexpr std::int64_t kMaxId = 100'000'000;

[[noreturn]] void fail(const std::string& pointer, const std::string& what) {
  throw InputError("#" + pointer, what);
}

std::string sub(const std::string& pointer, const std::string& key) { return pointer + "/" + key; }
std::string sub(const std::string& pointer, size_t i) { return pointer + "/" + std::to_string(i); }

const json& field(const json& j, const std::string& pointer, const char* key) {
  if (!j.is_object()) fail(pointer, "expected an object");
  const auto it = j.find(key);
  if (it == j.end()) fail(sub(pointer, key), "is missing");
  return *it;
}
const json* optional_field(const json& j, const std::string& pointer, const char* key) {
  if (!j.is_object()) fail(pointer, "expected an object");
  const auto it = j.find(key);
  return it == j.end() || it->is_null() ? nullptr : &*it;
}

// Refuses keys of an object other than `valid`: a misspelt key ("lockd") would
// otherwise be dropped without a word.
void only_keys(const json& j, const std::string& pointer,
               std::initializer_list<const char*> valid) {
  if (!j.is_object()) fail(pointer, "expected an object");
  for (const auto& entry : j.items()) {
    // Not a structured binding: clang 14 (make sanitize) cannot capture one.
    const std::string& key = entry.key();
    if (std::none_of(valid.begin(), valid.end(), [&](const char* v) { return key == v; })) {
      std::string list;
      for (const char* v : valid) list += (list.empty() ? "" : ", ") + std::string(v);
      fail(sub(pointer, key), "unknown key; valid: " + list);
    }
  }
}

// Ids index vectors: an id far beyond the number of entries would make a
// small file allocate gigabytes.
void check_id_density(std::int64_t id, std::size_t num_entries, const std::string& pointer) {
  if (static_cast<std::uint64_t>(id) > 64 * static_cast<std::uint64_t>(num_entries) + 4096) {
    fail(pointer, "id " + std::to_string(id) + " is far beyond the " + std::to_string(num_entries) +
                      " entries listed");
  }
}

double as_double(const json& j, const std::string& pointer) {
  if (!j.is_number()) fail(pointer, "expected a number");
  const double x = j.get<double>();
  if (!std::isfinite(x)) fail(pointer, "expected a finite number");
  return x;
}
std::int64_t as_int(const json& j, const std::string& pointer, std::int64_t lo, std::int64_t hi) {
  if (!j.is_number_integer()) fail(pointer, "expected an integer");
  const std::int64_t x = j.get<std::int64_t>();
  if (x < lo || x > hi) {
    fail(pointer, "expected an integer in " + std::to_string(lo) + ".." + std::to_string(hi));
  }
  return x;
}
bool as_bool(const json& j, const std::string& pointer) {
  if (!j.is_boolean()) fail(pointer, "expected true or false");
  return j.get<bool>();
}
const json& as_array(const json& j, const std::string& pointer, std::optional<size_t> size = {}) {
  if (!j.is_array()) fail(pointer, "expected an array");
  if (size && j.size() != *size) fail(pointer, "expected " + std::to_string(*size) + " values");
  return j;
}
Vec3 as_vec3(const json& j, const std::string& pointer) {
  as_array(j, pointer, 3);
  return {as_double(j[0], sub(pointer, 0)), as_double(j[1], sub(pointer, 1)),
          as_double(j[2], sub(pointer, 2))};
}
VertexId as_vertex(const json& j, const std::string& pointer) {
  return VertexId{static_cast<std::int32_t>(as_int(j, pointer, 0, kMaxId))};
}
BlockId as_block(const json& j, const std::string& pointer) {
  return BlockId{static_cast<std::int32_t>(as_int(j, pointer, 0, kMaxId))};
}
EdgeKey as_edge(const json& j, const std::string& pointer) {
  as_array(j, pointer, 2);
  return EdgeKey{as_vertex(j[0], sub(pointer, 0)), as_vertex(j[1], sub(pointer, 1))};
}
json vec3_json(const Vec3& v) { return json::array({v.x(), v.y(), v.z()}); }
json edge_json(const EdgeKey& e) { return json::array({e.a.value, e.b.value}); }

// ---- edits ----

void target_to_json(const ChainTarget& t, json& j) {
  if (const auto* e = std::get_if<EdgeChainRef>(&t)) {
    j["edge"] = edge_json(e->edge);
  } else if (const auto* b = std::get_if<BlockAxisChainRef>(&t)) {
    j["block"] = b->block.value;
    j["axis"] = b->axis;
  } else {
    j["all"] = true;
  }
}
ChainTarget target_from_json(const json& j, const std::string& p) {
  const json* edge = optional_field(j, p, "edge");
  const json* block = optional_field(j, p, "block");
  const json* all = optional_field(j, p, "all");
  if ((edge != nullptr) + (block != nullptr) + (all != nullptr && as_bool(*all, sub(p, "all"))) !=
      1) {
    fail(p, "give exactly one target: \"edge\": [a, b], \"block\" with \"axis\", or \"all\": true");
  }
  if (edge) return EdgeChainRef{as_edge(*edge, sub(p, "edge"))};
  if (block) {
    return BlockAxisChainRef{as_block(*block, sub(p, "block")),
                             static_cast<int>(as_int(field(j, p, "axis"), sub(p, "axis"), 0, 2))};
  }
  return AllChains{};
}

struct EditToJson {
  json& j;
  void operator()(const MoveVertex& e) const {
    j["vertex"] = e.vertex.value;
    if (e.by) j["by"] = vec3_json(*e.by);
    if (e.to) j["to"] = vec3_json(*e.to);
  }
  void operator()(const MoveEdge& e) const {
    j["edge"] = edge_json(e.edge);
    j["by"] = vec3_json(e.by);
  }
  void operator()(const MoveFace& e) const {
    j["block"] = e.face.block.value;
    j["side"] = e.face.side;
    j["by"] = vec3_json(e.by);
  }
  void operator()(const LockVertex& e) const { j["vertex"] = e.vertex.value; }
  void operator()(const UnlockVertex& e) const { j["vertex"] = e.vertex.value; }
  void operator()(const SplitBlock& e) const {
    j["block"] = e.block.value;
    if (e.axis) j["axis"] = *e.axis;
    if (e.edge) j["edge"] = edge_json(*e.edge);
    j["t"] = e.t;
  }
  void operator()(const ExtrudeFace& e) const {
    j["block"] = e.face.block.value;
    j["side"] = e.face.side;
    j["distance"] = e.distance;
  }
  void operator()(const DeleteBlock& e) const { j["block"] = e.block.value; }
  void operator()(const Mirror& e) const {
    json blocks = json::array();
    for (const BlockId b : e.blocks) blocks.push_back(b.value);
    j["blocks"] = blocks;
    j["point"] = vec3_json(e.point);
    j["normal"] = vec3_json(e.normal);
    if (e.tolerance) j["tolerance"] = *e.tolerance;
  }
  void operator()(const OGrid& e) const {
    json blocks = json::array();
    for (const BlockId b : e.blocks) blocks.push_back(b.value);
    j["blocks"] = blocks;
    j["core"] = e.core;
    if (e.axis) j["axis"] = *e.axis;
    if (e.layer_divisions) j["layer_divisions"] = *e.layer_divisions;
  }
  void operator()(const SetDivisions& e) const {
    target_to_json(e.target, j);
    if (e.count) j["count"] = *e.count;
    if (e.element_size) j["element_size"] = *e.element_size;
  }
  void operator()(const SetGrading& e) const {
    target_to_json(e.target, j);
    j["ratio"] = e.ratio;
  }
};

int as_side(const json& j, const std::string& p) {
  return static_cast<int>(as_int(field(j, p, "side"), sub(p, "side"), 0, 5));
}
std::optional<Vec3> optional_vec3(const json& j, const std::string& p, const char* key) {
  const json* v = optional_field(j, p, key);
  return v ? std::optional<Vec3>(as_vec3(*v, sub(p, key))) : std::nullopt;
}
std::optional<double> optional_double(const json& j, const std::string& p, const char* key) {
  const json* v = optional_field(j, p, key);
  return v ? std::optional<double>(as_double(*v, sub(p, key))) : std::nullopt;
}

std::vector<BlockId> optional_blocks(const json& j, const std::string& p) {
  std::vector<BlockId> blocks;
  if (const json* b = optional_field(j, p, "blocks")) {
    as_array(*b, sub(p, "blocks"));
    for (size_t i = 0; i < b->size(); ++i)
      blocks.push_back(as_block((*b)[i], sub(sub(p, "blocks"), i)));
  }
  return blocks;
}

Edit mirror_from_json(const json& j, const std::string& p) {
  const std::vector<BlockId> blocks = optional_blocks(j, p);
  Mirror m;
  if (const json* plane = optional_field(j, p, "plane")) {
    static const std::map<std::string, int> kAxes = {{"x", 0}, {"y", 1}, {"z", 2}};
    const auto it = plane->is_string() ? kAxes.find(plane->get<std::string>()) : kAxes.end();
    if (it == kAxes.end()) fail(sub(p, "plane"), "expected \"x\", \"y\" or \"z\"");
    const json* offset = optional_field(j, p, "offset");
    m = mirror_about_coordinate_plane(blocks, it->second,
                                      offset ? as_double(*offset, sub(p, "offset")) : 0.0);
  } else {
    m.blocks = blocks;
    m.point = as_vec3(field(j, p, "point"), sub(p, "point"));
    m.normal = as_vec3(field(j, p, "normal"), sub(p, "normal"));
  }
  m.tolerance = optional_double(j, p, "tolerance");
  return m;
}

}  // namespace

json to_json(const Edit& e) {
  json j = json::object();
  j["type"] = edit_type_name(e);
  std::visit(EditToJson{j}, e);
  return j;
}

namespace {

// The fields each edit type takes besides "type"; any other key is refused
// (a misspelt optional field would otherwise be ignored without a word).
const std::map<std::string, std::vector<std::string>>& edit_fields() {
  static const std::map<std::string, std::vector<std::string>> kFields = {
      {"move_vertex", {"vertex", "by", "to"}},
      {"move_edge", {"edge", "by"}},
      {"move_face", {"block", "side", "by"}},
      {"lock_vertex", {"vertex"}},
      {"unlock_vertex", {"vertex"}},
      {"split_block", {"block", "axis", "edge", "t"}},
      {"extrude_face", {"block", "side", "distance"}},
      {"delete_block", {"block"}},
      {"mirror", {"blocks", "point", "normal", "plane", "offset", "tolerance"}},
      {"ogrid", {"blocks", "core", "axis", "layer_divisions"}},
      {"set_divisions", {"edge", "block", "axis", "all", "count", "element_size"}},
      {"set_grading", {"edge", "block", "axis", "all", "ratio"}},
  };
  return kFields;
}

void check_edit_fields(const json& j, const std::string& p, const std::string& type) {
  const auto it = edit_fields().find(type);
  if (it == edit_fields().end()) return;  // an unknown type is reported below
  const std::vector<std::string>& valid = it->second;
  for (const auto& [key, value] : j.items()) {
    if (key != "type" && std::find(valid.begin(), valid.end(), key) == valid.end()) {
      std::string list;
      for (const std::string& v : valid) list += (list.empty() ? "" : ", ") + v;
      fail(sub(p, key), "unknown field of " + type + "; valid: type, " + list);
    }
  }
}

}  // namespace

Edit edit_from_json(const json& j, const std::string& p) {
  const json& type_j = field(j, p, "type");
  if (!type_j.is_string()) fail(sub(p, "type"), "expected a string");
  const std::string type = type_j.get<std::string>();
  check_edit_fields(j, p, type);
  if (type == "move_vertex") {
    return MoveVertex{as_vertex(field(j, p, "vertex"), sub(p, "vertex")), optional_vec3(j, p, "by"),
                      optional_vec3(j, p, "to")};
  }
  if (type == "move_edge") {
    return MoveEdge{as_edge(field(j, p, "edge"), sub(p, "edge")),
                    as_vec3(field(j, p, "by"), sub(p, "by"))};
  }
  if (type == "move_face") {
    return MoveFace{{as_block(field(j, p, "block"), sub(p, "block")), as_side(j, p)},
                    as_vec3(field(j, p, "by"), sub(p, "by"))};
  }
  if (type == "lock_vertex") return LockVertex{as_vertex(field(j, p, "vertex"), sub(p, "vertex"))};
  if (type == "unlock_vertex")
    return UnlockVertex{as_vertex(field(j, p, "vertex"), sub(p, "vertex"))};
  if (type == "split_block") {
    SplitBlock s;
    s.block = as_block(field(j, p, "block"), sub(p, "block"));
    if (const json* a = optional_field(j, p, "axis"))
      s.axis = static_cast<int>(as_int(*a, sub(p, "axis"), 0, 2));
    if (const json* e = optional_field(j, p, "edge")) s.edge = as_edge(*e, sub(p, "edge"));
    s.t = optional_double(j, p, "t").value_or(0.5);
    return s;
  }
  if (type == "extrude_face") {
    return ExtrudeFace{{as_block(field(j, p, "block"), sub(p, "block")), as_side(j, p)},
                       as_double(field(j, p, "distance"), sub(p, "distance"))};
  }
  if (type == "delete_block") return DeleteBlock{as_block(field(j, p, "block"), sub(p, "block"))};
  if (type == "mirror") return mirror_from_json(j, p);
  if (type == "ogrid") {
    OGrid o;
    o.blocks = optional_blocks(j, p);
    o.core = optional_double(j, p, "core").value_or(0.5);
    if (const json* a = optional_field(j, p, "axis"))
      o.axis = static_cast<int>(as_int(*a, sub(p, "axis"), 0, 2));
    if (const json* n = optional_field(j, p, "layer_divisions"))
      o.layer_divisions = static_cast<Index>(as_int(*n, sub(p, "layer_divisions"), 1, 1'000'000));
    return o;
  }
  if (type == "set_divisions") {
    SetDivisions s;
    s.target = target_from_json(j, p);
    if (const json* c = optional_field(j, p, "count")) {
      s.count = static_cast<Index>(as_int(*c, sub(p, "count"), 1, 1'000'000));
    }
    s.element_size = optional_double(j, p, "element_size");
    return s;
  }
  if (type == "set_grading") {
    return SetGrading{target_from_json(j, p), as_double(field(j, p, "ratio"), sub(p, "ratio"))};
  }
  fail(sub(p, "type"), "unknown edit type \"" + type +
                           "\"; valid types: move_vertex, move_edge, move_face, lock_vertex, "
                           "unlock_vertex, split_block, extrude_face, delete_block, mirror, "
                           "ogrid, set_divisions, set_grading");
}

json to_json(const BlockStructure& s) {
  json vertices = json::array();
  for (const VertexId v : s.vertex_ids()) {
    json jv = {{"id", v.value}, {"position", vec3_json(s.vertex(v).position)}};
    if (s.vertex(v).locked) jv["locked"] = true;
    vertices.push_back(std::move(jv));
  }
  json blocks = json::array();
  for (const BlockId b : s.block_ids()) {
    json ids = json::array();
    for (const VertexId v : s.block(b).vertices) ids.push_back(v.value);
    blocks.push_back({{"id", b.value}, {"vertices", std::move(ids)}});
  }
  json seeds = json::array();
  for (const auto& [edge, seed] : s.seeds) {
    json js = {{"edge", edge_json(edge)}, {"divisions", seed.divisions}};
    if (seed.grading != 1.0) js["grading"] = seed.grading;
    seeds.push_back(std::move(js));
  }
  return {{"vertices", std::move(vertices)},
          {"blocks", std::move(blocks)},
          {"seeds", std::move(seeds)}};
}

BlockStructure block_structure_from_json(const json& j, const std::string& p) {
  BlockStructure s;
  const std::string pv = sub(p, "vertices");
  const json& vertices = as_array(field(j, p, "vertices"), pv);
  for (size_t i = 0; i < vertices.size(); ++i) {
    const std::string pi = sub(pv, i);
    only_keys(vertices[i], pi, {"id", "position", "locked"});
    const VertexId id = as_vertex(field(vertices[i], pi, "id"), sub(pi, "id"));
    check_id_density(id.value, vertices.size(), sub(pi, "id"));
    if (s.vertices.size() <= static_cast<size_t>(id.value))
      s.vertices.resize(static_cast<size_t>(id.value) + 1);
    auto& slot = s.vertices[static_cast<size_t>(id.value)];
    if (slot) fail(sub(pi, "id"), "vertex id " + std::to_string(id.value) + " is used twice");
    Vertex v;
    v.position = as_vec3(field(vertices[i], pi, "position"), sub(pi, "position"));
    if (const json* l = optional_field(vertices[i], pi, "locked"))
      v.locked = as_bool(*l, sub(pi, "locked"));
    slot = v;
  }
  const std::string pb = sub(p, "blocks");
  const json& blocks = as_array(field(j, p, "blocks"), pb);
  for (size_t i = 0; i < blocks.size(); ++i) {
    const std::string pi = sub(pb, i);
    only_keys(blocks[i], pi, {"id", "vertices"});
    const BlockId id = as_block(field(blocks[i], pi, "id"), sub(pi, "id"));
    check_id_density(id.value, blocks.size(), sub(pi, "id"));
    if (s.blocks.size() <= static_cast<size_t>(id.value))
      s.blocks.resize(static_cast<size_t>(id.value) + 1);
    auto& slot = s.blocks[static_cast<size_t>(id.value)];
    if (slot) fail(sub(pi, "id"), "block id " + std::to_string(id.value) + " is used twice");
    const std::string pc = sub(pi, "vertices");
    const json& corners = as_array(field(blocks[i], pi, "vertices"), pc, 8);
    Block b;
    for (size_t k = 0; k < 8; ++k) {
      b.vertices[k] = as_vertex(corners[k], sub(pc, k));
      if (!s.has_vertex(b.vertices[k])) {
        fail(sub(pc, k),
             "refers to vertex " + std::to_string(b.vertices[k].value) + ", which is not listed");
      }
    }
    slot = b;
  }
  const std::string ps = sub(p, "seeds");
  const json& seeds = as_array(field(j, p, "seeds"), ps);
  for (size_t i = 0; i < seeds.size(); ++i) {
    const std::string pi = sub(ps, i);
    only_keys(seeds[i], pi, {"edge", "divisions", "grading"});
    const EdgeKey e = as_edge(field(seeds[i], pi, "edge"), sub(pi, "edge"));
    if (!(e.a < e.b)) fail(sub(pi, "edge"), "expected the smaller vertex id first");
    EdgeSeed seed;
    seed.divisions = static_cast<Index>(
        as_int(field(seeds[i], pi, "divisions"), sub(pi, "divisions"), 1, 1'000'000));
    seed.grading = optional_double(seeds[i], pi, "grading").value_or(1.0);
    if (!(seed.grading > 0)) fail(sub(pi, "grading"), "expected a positive number");
    if (!s.seeds.emplace(e, seed).second) fail(sub(pi, "edge"), "this edge has two seeds");
  }
  s.trim_tail();
  return s;
}

json to_json(const History& h) {
  json states = json::array();
  for (const BlockStructure& s : h.states()) states.push_back(to_json(s));
  json steps = json::array();
  for (const HistoryStep& step : h.steps()) {
    json edits = json::array();
    for (const Edit& e : step.edits) edits.push_back(to_json(e));
    json js = {{"edits", std::move(edits)}};
    if (!step.gesture.empty()) js["gesture"] = step.gesture;
    steps.push_back(std::move(js));
  }
  return {{"cursor", h.cursor()}, {"states", std::move(states)}, {"steps", std::move(steps)}};
}

History history_from_json(const json& j, const std::string& p) {
  const std::string pst = sub(p, "states");
  const json& states_j = as_array(field(j, p, "states"), pst);
  std::vector<BlockStructure> states;
  for (size_t i = 0; i < states_j.size(); ++i)
    states.push_back(block_structure_from_json(states_j[i], sub(pst, i)));
  const std::string psp = sub(p, "steps");
  const json& steps_j = as_array(field(j, p, "steps"), psp);
  std::vector<HistoryStep> steps;
  for (size_t i = 0; i < steps_j.size(); ++i) {
    const std::string pi = sub(psp, i);
    HistoryStep step;
    const json& edits = as_array(field(steps_j[i], pi, "edits"), sub(pi, "edits"));
    for (size_t k = 0; k < edits.size(); ++k)
      step.edits.push_back(edit_from_json(edits[k], sub(sub(pi, "edits"), k)));
    if (const json* g = optional_field(steps_j[i], pi, "gesture")) {
      if (!g->is_string()) fail(sub(pi, "gesture"), "expected a string");
      step.gesture = g->get<std::string>();
    }
    steps.push_back(std::move(step));
  }
  if (states.size() != steps.size() + 1) {
    fail(pst, "has " + std::to_string(states.size()) + " states for " +
                  std::to_string(steps.size()) + " steps; expected one state more than steps");
  }
  const auto cursor = static_cast<size_t>(as_int(field(j, p, "cursor"), sub(p, "cursor"), 0,
                                                 static_cast<std::int64_t>(states.size()) - 1));
  return History(std::move(states), std::move(steps), cursor);
}

}  // namespace femesh

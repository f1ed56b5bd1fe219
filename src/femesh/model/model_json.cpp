// See model_json.hpp.
#include "femesh/model/model_json.hpp"

#include <cmath>
#include <initializer_list>
#include <optional>

#include "femesh/core/error.hpp"

namespace femesh {

using nlohmann::json;

namespace {

// ---- writing -----------------------------------------------------------------

json point(const Point3& p) { return {p[0], p[1], p[2]}; }

json face_json(const BlockFaceRef& f) { return {{"block", f.block}, {"side", f.side}}; }

void put_part(json& j, const std::string& part) {
  if (!part.empty()) j["part"] = part;
}

// ---- reading -----------------------------------------------------------------

// A JSON value with its pointer, for errors naming the field.
class Field {
 public:
  Field(const json& j, std::string pointer, const std::string& where)
      : j_(j), pointer_(std::move(pointer)), where_(where) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(where_ + "#" + pointer_, what);
  }
  const json& value() const { return j_; }

  void expect_object(std::initializer_list<const char*> keys) const {
    if (!j_.is_object()) fail("expected an object");
    for (const auto& [k, v] : j_.items()) {
      bool known = false;
      std::string valid;
      for (const char* key : keys) {
        known = known || k == key;
        valid += (valid.empty() ? "" : ", ") + std::string(key);
      }
      if (!known) Field(v, pointer_ + "/" + k, where_).fail("unknown key; valid: " + valid);
    }
  }
  bool has(const char* key) const { return j_.contains(key); }
  Field at(const char* key) const {
    if (!j_.contains(key)) Field(j_, pointer_ + "/" + key, where_).fail("is missing");
    return {j_.at(key), pointer_ + "/" + key, where_};
  }
  std::vector<Field> array() const {
    if (!j_.is_array()) fail("expected an array");
    std::vector<Field> out;
    for (size_t i = 0; i < j_.size(); ++i)
      out.emplace_back(j_[i], pointer_ + "/" + std::to_string(i), where_);
    return out;
  }
  std::vector<Field> array_at(const char* key) const {
    if (!has(key)) return {};
    return at(key).array();
  }
  double number() const {
    if (!j_.is_number() || !std::isfinite(j_.get<double>())) fail("expected a finite number");
    return j_.get<double>();
  }
  double number_at(const char* key, double fallback) const {
    return has(key) ? at(key).number() : fallback;
  }
  std::int64_t integer() const {
    if (!j_.is_number_integer()) fail("expected an integer");
    const auto v = j_.get<std::int64_t>();
    if (v < -2147483647 || v > 2147483647) fail("is out of range");
    return v;
  }
  bool boolean_at(const char* key, bool fallback) const {
    if (!has(key)) return fallback;
    const Field f = at(key);
    if (!f.j_.is_boolean()) f.fail("expected true or false");
    return f.j_.get<bool>();
  }
  std::string string() const {
    if (!j_.is_string()) fail("expected a string");
    return j_.get<std::string>();
  }
  std::string string_at(const char* key, const std::string& fallback) const {
    return has(key) ? at(key).string() : fallback;
  }
  Point3 point() const {
    if (!j_.is_array() || j_.size() != 3) fail("expected 3 numbers [x, y, z]");
    Point3 p{};
    const std::vector<Field> a = array();
    for (int i = 0; i < 3; ++i) p[i] = a[i].number();
    return p;
  }
  // The one key of `keys` present (a rule), refusing none or several.
  std::string one_of(std::initializer_list<const char*> keys) const {
    std::string found, valid;
    for (const char* k : keys) {
      valid += (valid.empty() ? "" : ", ") + std::string(k);
      if (has(k)) {
        if (!found.empty()) fail("has both \"" + found + "\" and \"" + k + "\"; give one rule");
        found = k;
      }
    }
    if (found.empty()) fail("needs one rule: " + valid);
    return found;
  }

 private:
  const json& j_;
  std::string pointer_;
  const std::string& where_;
};

BlockFaceRef read_face(const Field& f) {
  f.expect_object({"block", "side"});
  return {static_cast<std::int32_t>(f.at("block").integer()),
          static_cast<int>(f.at("side").integer())};
}

NodeSetDef read_node_set(const Field& f) {
  f.expect_object({"name", "part", "block_face", "box", "sphere", "frustum", "nearest", "ids",
                   "union", "difference"});
  NodeSetDef d{f.at("name").string(), f.string_at("part", ""), {}};
  const std::string rule =
      f.one_of({"block_face", "box", "sphere", "frustum", "nearest", "ids", "union", "difference"});
  const Field r = f.at(rule.c_str());
  if (rule == "block_face") {
    d.rule = node_rule::BlockFace{read_face(r)};
  } else if (rule == "box") {
    r.expect_object({"min", "max", "surface_only"});
    d.rule = node_rule::Box{r.at("min").point(), r.at("max").point(),
                            r.boolean_at("surface_only", false)};
  } else if (rule == "sphere") {
    r.expect_object({"centre", "radius", "surface_only"});
    d.rule = node_rule::Sphere{r.at("centre").point(), r.at("radius").number(),
                               r.boolean_at("surface_only", false)};
  } else if (rule == "frustum") {
    r.expect_object({"planes", "surface_only"});
    node_rule::Frustum fr{{}, r.boolean_at("surface_only", false)};
    for (const Field& plane : r.array_at("planes")) {
      const std::vector<Field> abcd = plane.array();
      if (abcd.size() != 4) plane.fail("expected a plane [nx, ny, nz, d] (4 numbers)");
      fr.planes.push_back({abcd[0].number(), abcd[1].number(), abcd[2].number(), abcd[3].number()});
    }
    d.rule = fr;
  } else if (rule == "nearest") {
    r.expect_object({"point"});
    d.rule = node_rule::Nearest{r.at("point").point()};
  } else if (rule == "ids") {
    node_rule::Ids ids;
    for (const Field& id : r.array()) ids.ids.push_back(static_cast<Index>(id.integer()));
    d.rule = ids;
  } else if (rule == "union") {
    node_rule::Union u;
    for (const Field& s : r.array()) u.sets.push_back(s.string());
    d.rule = u;
  } else {
    const std::vector<Field> ab = r.array();
    if (ab.size() != 2) r.fail("expected 2 set names [a, b] (a minus b)");
    d.rule = node_rule::Difference{ab[0].string(), ab[1].string()};
  }
  return d;
}

ElementSetDef read_element_set(const Field& f) {
  f.expect_object({"name", "part", "blocks", "box", "material"});
  ElementSetDef d{f.at("name").string(), f.string_at("part", ""), {}};
  const std::string rule = f.one_of({"blocks", "box", "material"});
  const Field r = f.at(rule.c_str());
  if (rule == "blocks") {
    element_rule::Blocks b;
    for (const Field& id : r.array()) b.blocks.push_back(static_cast<std::int32_t>(id.integer()));
    d.rule = b;
  } else if (rule == "box") {
    r.expect_object({"min", "max", "all_nodes"});
    d.rule = element_rule::Box{r.at("min").point(), r.at("max").point(),
                               r.boolean_at("all_nodes", false)};
  } else {
    d.rule = element_rule::Material{r.string()};
  }
  return d;
}

SurfaceDef read_surface(const Field& f) {
  f.expect_object({"name", "part", "block_face", "box"});
  SurfaceDef d{f.at("name").string(), f.string_at("part", ""), {}};
  const std::string rule = f.one_of({"block_face", "box"});
  const Field r = f.at(rule.c_str());
  if (rule == "block_face") {
    d.rule = surface_rule::BlockFace{read_face(r)};
  } else {
    r.expect_object({"min", "max"});
    d.rule = surface_rule::Box{r.at("min").point(), r.at("max").point()};
  }
  return d;
}

BoundaryDef read_boundary(const Field& f) {
  f.expect_object({"part", "node_set", "dofs", "value"});
  BoundaryDef b;
  b.part = f.string_at("part", "");
  b.node_set = f.at("node_set").string();
  const Field dofs = f.at("dofs");
  const std::vector<Field> d = dofs.array();
  if (d.size() != 2) dofs.fail("expected [first, last] degrees of freedom");
  b.first_dof = static_cast<int>(d[0].integer());
  b.last_dof = static_cast<int>(d[1].integer());
  b.value = f.number_at("value", 0.0);
  return b;
}

ForceDef read_force(const Field& f) {
  f.expect_object({"part", "node_set", "total", "distribution"});
  ForceDef d;
  d.part = f.string_at("part", "");
  d.node_set = f.at("node_set").string();
  d.total = f.at("total").point();
  const std::string dist = f.string_at("distribution", "equal");
  if (dist == "equal") {
    d.distribution = ForceDistribution::equal;
  } else if (dist == "area") {
    d.distribution = ForceDistribution::area;
  } else {
    f.at("distribution").fail("expected \"equal\" or \"area\"");
  }
  return d;
}

PressureDef read_pressure(const Field& f) {
  f.expect_object({"part", "surface", "value"});
  return {f.string_at("part", ""), f.at("surface").string(), f.at("value").number()};
}

StepDef read_step(const Field& f) {
  f.expect_object({"name", "nlgeom", "time_period", "initial_increment", "min_increment",
                   "max_increments", "output", "boundaries", "forces", "pressures"});
  StepDef s;
  s.name = f.at("name").string();
  s.nlgeom = f.boolean_at("nlgeom", false);
  s.time_period = f.number_at("time_period", 1.0);
  s.initial_increment = f.number_at("initial_increment", s.time_period);
  s.min_increment = f.number_at("min_increment", 1e-5 * s.time_period);
  if (f.has("max_increments"))
    s.max_increments = static_cast<int>(f.at("max_increments").integer());
  if (f.has("output")) {
    const Field o = f.at("output");
    o.expect_object({"displacements", "reaction_forces", "stresses", "strains"});
    s.output = {o.boolean_at("displacements", true), o.boolean_at("reaction_forces", true),
                o.boolean_at("stresses", true), o.boolean_at("strains", false)};
  }
  for (const Field& b : f.array_at("boundaries")) s.boundaries.push_back(read_boundary(b));
  for (const Field& l : f.array_at("forces")) s.forces.push_back(read_force(l));
  for (const Field& p : f.array_at("pressures")) s.pressures.push_back(read_pressure(p));
  return s;
}

}  // namespace

json to_json(const NodeSetDef& s) {
  json j = {{"name", s.name}};
  put_part(j, s.part);
  std::visit(
      [&](const auto& r) {
        using R = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<R, node_rule::BlockFace>) {
          j["block_face"] = face_json(r.face);
        } else if constexpr (std::is_same_v<R, node_rule::Box>) {
          j["box"] = {
              {"min", point(r.min)}, {"max", point(r.max)}, {"surface_only", r.surface_only}};
        } else if constexpr (std::is_same_v<R, node_rule::Sphere>) {
          j["sphere"] = {
              {"centre", point(r.centre)}, {"radius", r.radius}, {"surface_only", r.surface_only}};
        } else if constexpr (std::is_same_v<R, node_rule::Frustum>) {
          j["frustum"] = {{"planes", r.planes}, {"surface_only", r.surface_only}};
        } else if constexpr (std::is_same_v<R, node_rule::Nearest>) {
          j["nearest"] = {{"point", point(r.point)}};
        } else if constexpr (std::is_same_v<R, node_rule::Ids>) {
          j["ids"] = r.ids;
        } else if constexpr (std::is_same_v<R, node_rule::Union>) {
          j["union"] = r.sets;
        } else {
          j["difference"] = {r.a, r.b};
        }
      },
      s.rule);
  return j;
}

json to_json(const ElementSetDef& s) {
  json j = {{"name", s.name}};
  put_part(j, s.part);
  if (const auto* b = std::get_if<element_rule::Blocks>(&s.rule)) {
    j["blocks"] = b->blocks;
  } else if (const auto* box = std::get_if<element_rule::Box>(&s.rule)) {
    j["box"] = {{"min", point(box->min)}, {"max", point(box->max)}, {"all_nodes", box->all_nodes}};
  } else {
    j["material"] = std::get<element_rule::Material>(s.rule).material;
  }
  return j;
}

json to_json(const SurfaceDef& s) {
  json j = {{"name", s.name}};
  put_part(j, s.part);
  if (const auto* f = std::get_if<surface_rule::BlockFace>(&s.rule)) {
    j["block_face"] = face_json(f->face);
  } else {
    const auto& b = std::get<surface_rule::Box>(s.rule);
    j["box"] = {{"min", point(b.min)}, {"max", point(b.max)}};
  }
  return j;
}

json to_json(const MaterialDef& m) {
  json j = {{"name", m.name}, {"E", m.youngs_modulus}, {"nu", m.poisson_ratio}};
  if (m.density) j["density"] = *m.density;
  return j;
}

json to_json(const SectionDef& s) {
  json j = {{"element_set", s.element_set}, {"material", s.material}};
  put_part(j, s.part);
  return j;
}

json to_json(const BoundaryDef& b) {
  json j = {{"node_set", b.node_set}, {"dofs", {b.first_dof, b.last_dof}}, {"value", b.value}};
  put_part(j, b.part);
  return j;
}

json to_json(const ForceDef& f) {
  json j = {{"node_set", f.node_set},
            {"total", point(f.total)},
            {"distribution", f.distribution == ForceDistribution::area ? "area" : "equal"}};
  put_part(j, f.part);
  return j;
}

json to_json(const PressureDef& p) {
  json j = {{"surface", p.surface}, {"value", p.value}};
  put_part(j, p.part);
  return j;
}

json to_json(const StepDef& s) {
  json j = {{"name", s.name},
            {"nlgeom", s.nlgeom},
            {"time_period", s.time_period},
            {"initial_increment", s.initial_increment},
            {"min_increment", s.min_increment},
            {"max_increments", s.max_increments},
            {"output",
             {{"displacements", s.output.displacements},
              {"reaction_forces", s.output.reaction_forces},
              {"stresses", s.output.stresses},
              {"strains", s.output.strains}}}};
  j["boundaries"] = json::array();
  for (const BoundaryDef& b : s.boundaries) j["boundaries"].push_back(to_json(b));
  j["forces"] = json::array();
  for (const ForceDef& f : s.forces) j["forces"].push_back(to_json(f));
  j["pressures"] = json::array();
  for (const PressureDef& p : s.pressures) j["pressures"].push_back(to_json(p));
  return j;
}

json to_json(const ModelDefinition& m) {
  json j = json::object();
  auto list = [&](const char* key, const auto& items) {
    j[key] = json::array();
    for (const auto& item : items) j[key].push_back(to_json(item));
  };
  list("node_sets", m.node_sets);
  list("element_sets", m.element_sets);
  list("surfaces", m.surfaces);
  list("materials", m.materials);
  list("sections", m.sections);
  list("boundaries", m.boundaries);
  list("steps", m.steps);
  return j;
}

ModelDefinition model_definition_from_json(const json& j, const std::string& where,
                                           const std::string& pointer) {
  const Field f(j, pointer, where);
  f.expect_object(
      {"node_sets", "element_sets", "surfaces", "materials", "sections", "boundaries", "steps"});
  ModelDefinition m;
  for (const Field& s : f.array_at("node_sets")) m.node_sets.push_back(read_node_set(s));
  for (const Field& s : f.array_at("element_sets")) m.element_sets.push_back(read_element_set(s));
  for (const Field& s : f.array_at("surfaces")) m.surfaces.push_back(read_surface(s));
  for (const Field& s : f.array_at("materials")) {
    s.expect_object({"name", "E", "nu", "density"});
    MaterialDef mat{s.at("name").string(), s.at("E").number(), s.at("nu").number(), std::nullopt};
    if (s.has("density")) mat.density = s.at("density").number();
    m.materials.push_back(mat);
  }
  for (const Field& s : f.array_at("sections")) {
    s.expect_object({"part", "element_set", "material"});
    m.sections.push_back(
        {s.string_at("part", ""), s.at("element_set").string(), s.at("material").string()});
  }
  for (const Field& b : f.array_at("boundaries")) m.boundaries.push_back(read_boundary(b));
  for (const Field& s : f.array_at("steps")) m.steps.push_back(read_step(s));
  return m;
}

}  // namespace femesh

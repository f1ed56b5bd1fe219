// See check_model_definition.hpp.
#include "femesh/model/check_model_definition.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

// What is defined so far, per part: name -> kind ("node set", ...).
using PartNames = std::map<std::string, std::map<std::string, std::string>>;

std::string join(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s.empty() ? "none" : s;
}

void check_name(const std::string& where, const std::string& name) {
  if (!is_valid_name(name)) {
    throw InputError(where,
                     "is not a valid name (1..40 letters, digits and '_', starting with "
                     "a letter)");
  }
}

void check_finite(const std::string& where, const std::string& what, double v) {
  if (!std::isfinite(v)) throw InputError(where, what + " is not a finite number");
}

void check_box(const std::string& where, const Point3& min, const Point3& max) {
  for (int a = 0; a < 3; ++a) {
    check_finite(where, "the box", min[a]);
    check_finite(where, "the box", max[a]);
    if (min[a] > max[a]) {
      throw InputError(where, fmt::format("the box's min {} is above its max {} along {}", min[a],
                                          max[a], "xyz"[a]));
    }
  }
}

class Checker {
 public:
  Checker(const std::vector<std::string>& parts) : parts_(parts) {
    if (parts_.empty()) throw InputError("model", "the project has no parts");
    for (const std::string& p : parts_) {
      names_[p][std::string(kPartNodesSet)] = "node set";
      names_[p][std::string(kPartSurfaceNodesSet)] = "node set";
      names_[p][std::string(kPartElementsSet)] = "element set";
      names_[p][std::string(kPartBoundarySurface)] = "surface";
    }
  }

  const std::string& part(const std::string& where, const std::string& p) const {
    const std::string& r = resolved_part(p, parts_);
    if (std::find(parts_.begin(), parts_.end(), r) == parts_.end())
      throw InputError(where, fmt::format("unknown part '{}'; parts: {}", r, join(parts_)));
    return r;
  }

  // Declares a set or surface of a part, refusing duplicates.
  void declare(const std::string& where, const std::string& part, const std::string& name,
               const std::string& kind) {
    check_name(where, name);
    if (name == kPartNodesSet || name == kPartSurfaceNodesSet || name == kPartElementsSet ||
        name == kPartBoundarySurface) {
      throw InputError(where, fmt::format("'{}' is reserved: every part has node sets 'nodes' and "
                                          "'surface_nodes', element set 'elements' and surface "
                                          "'boundary'",
                                          name));
    }
    auto& in_part = names_[part];
    if (const auto it = in_part.find(name); it != in_part.end()) {
      throw InputError(where, fmt::format("duplicate name: part '{}' already has a {} '{}'", part,
                                          it->second, name));
    }
    in_part[name] = kind;
  }

  // Refers to a set or surface of `kind` in `part` defined so far.
  void refer(const std::string& where, const std::string& part, const std::string& name,
             const std::string& kind) const {
    const auto& in_part = names_.at(part);
    if (const auto it = in_part.find(name); it != in_part.end()) {
      if (it->second == kind) return;
      throw InputError(
          where, fmt::format("'{}' of part '{}' is a {}, not a {}", name, part, it->second, kind));
    }
    for (const auto& [other, names] : names_) {
      if (other != part && names.count(name) != 0) {
        throw InputError(where, fmt::format("{} '{}' is in part '{}', not in part '{}'", kind, name,
                                            other, part));
      }
    }
    std::vector<std::string> known;
    for (const auto& [n, k] : in_part)
      if (k == kind) known.push_back(n);
    throw InputError(where, fmt::format("unknown {} '{}' in part '{}'; known: {}", kind, name, part,
                                        join(known)));
  }

 private:
  const std::vector<std::string>& parts_;
  PartNames names_;
};

void check_node_rule(const Checker& c, const std::string& where, const std::string& part,
                     const NodeSetRule& rule) {
  std::visit(
      [&](const auto& r) {
        using R = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<R, node_rule::BlockFace>) {
          if (r.face.block < 0) throw InputError(where, "block ids are >= 0");
          if (r.face.side < 0 || r.face.side > 5)
            throw InputError(where, "block face side must be 0..5 (u0 u1 v0 v1 w0 w1)");
        } else if constexpr (std::is_same_v<R, node_rule::Box>) {
          check_box(where, r.min, r.max);
        } else if constexpr (std::is_same_v<R, node_rule::Sphere>) {
          for (double v : r.centre) check_finite(where, "the centre", v);
          if (!(r.radius > 0) || !std::isfinite(r.radius))
            throw InputError(where, "the sphere's radius must be a positive number");
        } else if constexpr (std::is_same_v<R, node_rule::Frustum>) {
          if (r.planes.empty() || r.planes.size() > 6)
            throw InputError(where,
                             fmt::format("a frustum has 1 to 6 planes, not {}", r.planes.size()));
          for (const auto& pl : r.planes) {
            for (double v : pl) check_finite(where, "a frustum plane", v);
            if (pl[0] * pl[0] + pl[1] * pl[1] + pl[2] * pl[2] == 0)
              throw InputError(where, "a frustum plane's normal (nx, ny, nz) is zero");
          }
        } else if constexpr (std::is_same_v<R, node_rule::Nearest>) {
          for (double v : r.point) check_finite(where, "the point", v);
        } else if constexpr (std::is_same_v<R, node_rule::Ids>) {
          if (r.ids.empty()) throw InputError(where, "the list of node ids is empty");
          for (Index id : r.ids)
            if (id < 1) throw InputError(where, fmt::format("node id {} is not >= 1", id));
        } else if constexpr (std::is_same_v<R, node_rule::Union>) {
          if (r.sets.size() < 2) throw InputError(where, "a union needs at least 2 sets");
          for (const std::string& s : r.sets) c.refer(where, part, s, "node set");
        } else {
          c.refer(where, part, r.a, "node set");
          c.refer(where, part, r.b, "node set");
          if (r.a == r.b) throw InputError(where, "the difference of a set and itself is empty");
        }
      },
      rule);
}

void check_boundary(const Checker& c, const std::string& where, const BoundaryDef& b) {
  const std::string& part = c.part(where, b.part);
  c.refer(where, part, b.node_set, "node set");
  if (b.first_dof < 1 || b.first_dof > 3 || b.last_dof < 1 || b.last_dof > 3) {
    throw InputError(where, fmt::format("degree of freedom {}..{} is outside 1..3 (x, y, z)",
                                        b.first_dof, b.last_dof));
  }
  if (b.first_dof > b.last_dof) {
    throw InputError(where, fmt::format("first degree of freedom {} is after the last {}",
                                        b.first_dof, b.last_dof));
  }
  check_finite(where, "the value", b.value);
}

}  // namespace

const std::string& resolved_part(const std::string& part,
                                 const std::vector<std::string>& part_names) {
  return part.empty() && !part_names.empty() ? part_names.front() : part;
}

std::string item_name(const std::string& kind, const std::string& name, const std::string& part) {
  return fmt::format("{} '{}' of part '{}'", kind, name, part);
}

void check_model_definition(const ModelDefinition& m, const std::vector<std::string>& part_names,
                            const ModelCheckOptions& options) {
  Checker c(part_names);
  {
    std::set<std::string> seen;
    for (const std::string& p : part_names) {
      check_name(fmt::format("part '{}'", p), p);
      if (!seen.insert(p).second) throw InputError(fmt::format("part '{}'", p), "duplicate name");
    }
  }
  std::set<std::string> materials;
  for (const MaterialDef& mat : m.materials) {
    const std::string where = fmt::format("material '{}'", mat.name);
    check_name(where, mat.name);
    if (!materials.insert(mat.name).second)
      throw InputError(where, "duplicate name: a material of this name exists");
    if (!(mat.youngs_modulus > 0) || !std::isfinite(mat.youngs_modulus))
      throw InputError(where, fmt::format("E = {} must be > 0", mat.youngs_modulus));
    if (!(mat.poisson_ratio > -1 && mat.poisson_ratio < 0.5))
      throw InputError(where, fmt::format("nu = {} must be in (-1, 0.5)", mat.poisson_ratio));
    if (mat.density && (!(*mat.density > 0) || !std::isfinite(*mat.density)))
      throw InputError(where, fmt::format("density = {} must be > 0", *mat.density));
  }
  auto refer_material = [&](const std::string& where, const std::string& name) {
    if (materials.count(name) == 0) {
      throw InputError(where, fmt::format("unknown material '{}'; known: {}", name,
                                          join({materials.begin(), materials.end()})));
    }
  };

  for (const NodeSetDef& s : m.node_sets) {
    const std::string& part = c.part(fmt::format("node set '{}'", s.name), s.part);
    const std::string where = item_name("node set", s.name, part);
    check_node_rule(c, where, part, s.rule);
    c.declare(where, part, s.name, "node set");
  }
  for (const ElementSetDef& s : m.element_sets) {
    const std::string& part = c.part(fmt::format("element set '{}'", s.name), s.part);
    const std::string where = item_name("element set", s.name, part);
    std::visit(
        [&](const auto& r) {
          using R = std::decay_t<decltype(r)>;
          if constexpr (std::is_same_v<R, element_rule::Blocks>) {
            if (r.blocks.empty()) throw InputError(where, "the list of blocks is empty");
            for (std::int32_t b : r.blocks)
              if (b < 0) throw InputError(where, fmt::format("block id {} is not >= 0", b));
          } else if constexpr (std::is_same_v<R, element_rule::Box>) {
            check_box(where, r.min, r.max);
          } else {
            refer_material(where, r.material);
          }
        },
        s.rule);
    c.declare(where, part, s.name, "element set");
  }
  for (const SurfaceDef& s : m.surfaces) {
    const std::string& part = c.part(fmt::format("surface '{}'", s.name), s.part);
    const std::string where = item_name("surface", s.name, part);
    if (const auto* f = std::get_if<surface_rule::BlockFace>(&s.rule)) {
      if (f->face.block < 0) throw InputError(where, "block ids are >= 0");
      if (f->face.side < 0 || f->face.side > 5)
        throw InputError(where, "block face side must be 0..5 (u0 u1 v0 v1 w0 w1)");
    } else {
      const auto& b = std::get<surface_rule::Box>(s.rule);
      check_box(where, b.min, b.max);
    }
    c.declare(where, part, s.name, "surface");
  }
  for (size_t i = 0; i < m.sections.size(); ++i) {
    const SectionDef& s = m.sections[i];
    const std::string where =
        fmt::format("section {} ({} on {})", i + 1, s.material, s.element_set);
    const std::string& part = c.part(where, s.part);
    c.refer(where, part, s.element_set, "element set");
    refer_material(where, s.material);
    for (const ElementSetDef& e : m.element_sets) {
      if (e.name == s.element_set && resolved_part(e.part, part_names) == part &&
          std::holds_alternative<element_rule::Material>(e.rule)) {
        throw InputError(where, "a section cannot be over an element set chosen by material");
      }
    }
  }
  for (size_t i = 0; i < m.boundaries.size(); ++i) {
    check_boundary(c, fmt::format("boundary {} (on {})", i + 1, m.boundaries[i].node_set),
                   m.boundaries[i]);
  }
  std::set<std::string> steps;
  for (const StepDef& st : m.steps) {
    const std::string where = fmt::format("step '{}'", st.name);
    check_name(where, st.name);
    if (!steps.insert(st.name).second)
      throw InputError(where, "duplicate name: a step of this name exists");
    if (!(st.time_period > 0) || !std::isfinite(st.time_period))
      throw InputError(where, "the time period must be > 0");
    if (!(st.initial_increment > 0) || st.initial_increment > st.time_period)
      throw InputError(where, "the initial increment must be in (0, time period]");
    if (!(st.min_increment > 0) || st.min_increment > st.initial_increment)
      throw InputError(where, "the minimum increment must be in (0, initial increment]");
    if (st.max_increments < 1)
      throw InputError(where, "the maximum number of increments must be >= 1");
    if (options.for_solving && st.empty())
      throw InputError(where, "has nothing in it: add a boundary, a force or a pressure");
    for (size_t i = 0; i < st.boundaries.size(); ++i) {
      check_boundary(c,
                     fmt::format("{} boundary {} (on {})", where, i + 1, st.boundaries[i].node_set),
                     st.boundaries[i]);
    }
    for (size_t i = 0; i < st.forces.size(); ++i) {
      const ForceDef& f = st.forces[i];
      const std::string w = fmt::format("{} force {} (on {})", where, i + 1, f.node_set);
      c.refer(w, c.part(w, f.part), f.node_set, "node set");
      for (double v : f.total) check_finite(w, "the force", v);
    }
    for (size_t i = 0; i < st.pressures.size(); ++i) {
      const PressureDef& p = st.pressures[i];
      const std::string w = fmt::format("{} pressure {} (on {})", where, i + 1, p.surface);
      c.refer(w, c.part(w, p.part), p.surface, "surface");
      check_finite(w, "the pressure", p.value);
    }
  }
}

}  // namespace femesh

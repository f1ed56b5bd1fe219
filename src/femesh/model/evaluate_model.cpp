// See evaluate_model.hpp.
#include "femesh/model/evaluate_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>
#include <set>

#include "femesh/core/error.hpp"
#include "femesh/model/add_part.hpp"
#include "femesh/model/check_model_definition.hpp"
#include "femesh/model/distribute_force.hpp"
#include "femesh/model/part_topology.hpp"
#include "femesh/model/select_elements.hpp"
#include "femesh/model/select_faces.hpp"
#include "femesh/model/select_nodes.hpp"

namespace femesh {
namespace {

Vec3 vec(const Point3& p) { return {p[0], p[1], p[2]}; }

std::string full_name(const std::string& part, const std::string& name) {
  return part + "_" + name;
}

// What has been evaluated for one part: local names -> model ids.
struct PartState {
  PartTopology topology;
  NamedIds node_sets;
  NamedIds element_sets;
  std::map<std::string, bool> surfaces;  // defined surfaces
};

class Evaluator {
 public:
  Evaluator(const std::vector<MeshedPart>& parts, const ModelDefinition& def,
            const EvaluateOptions& options)
      : def_(def), all_parts_(options.all_parts), item_errors_(options.item_errors) {
    if (all_parts_.empty())
      for (const MeshedPart& p : parts) all_parts_.push_back(p.name);
    check_model_definition(def, all_parts_, {.for_solving = options.for_solving});
    model_.heading = options.heading;
    for (const MeshedPart& p : parts) {
      if (p.mesh == nullptr) throw InputError(fmt::format("part '{}'", p.name), "has no mesh");
      if (std::find(all_parts_.begin(), all_parts_.end(), p.name) == all_parts_.end())
        throw InputError(fmt::format("part '{}'", p.name), "is not a part of the project");
      const AddedPart added = add_part(model_, *p.mesh,
                                       {.name = p.name,
                                        .element_type = p.element_type,
                                        .surface = p.surface,
                                        .whole_part_sets = true});
      PartState& s = state_[p.name];
      s.topology = part_topology(model_, added.part, p.exterior_faces);
      for (const NodeSet& n : model_.node_sets) {
        for (std::string_view local : {kPartNodesSet, kPartSurfaceNodesSet}) {
          if (n.name == full_name(p.name, std::string(local)))
            s.node_sets[std::string(local)] = n.nodes;
        }
      }
      for (const ElementSet& e : model_.element_sets) {
        if (e.name == full_name(p.name, std::string(kPartElementsSet)))
          s.element_sets[std::string(kPartElementsSet)] = e.elements;
      }
      s.surfaces[std::string(kPartBoundarySurface)] = true;
    }
  }

  FeModel run() {
    for (const NodeSetDef& d : def_.node_sets) {
      PartState* s = part(d.part);
      if (s == nullptr) continue;
      const std::string& p = resolved_part(d.part, all_parts_);
      guarded(p, "node set", d.name, [&] {
        std::vector<Index> nodes = select_nodes(d.rule, model_, s->topology, s->node_sets,
                                                item_name("node set", d.name, p));
        s->node_sets[d.name] = nodes;
        model_.node_sets.push_back({full_name(p, d.name), std::move(nodes)});
      });
    }
    for (const ElementSetDef& d : def_.element_sets) {
      if (std::holds_alternative<element_rule::Material>(d.rule)) continue;
      add_element_set(d, {});
    }
    for (const SurfaceDef& d : def_.surfaces) {
      PartState* s = part(d.part);
      if (s == nullptr) continue;
      const std::string& p = resolved_part(d.part, all_parts_);
      guarded(p, "surface", d.name, [&] {
        model_.surfaces.push_back(
            {full_name(p, d.name),
             select_faces(d.rule, model_, s->topology, item_name("surface", d.name, p))});
        s->surfaces[d.name] = true;
      });
    }
    for (const MaterialDef& m : def_.materials)
      model_.materials.push_back({m.name, m.youngs_modulus, m.poisson_ratio, m.density});
    std::map<std::string, NamedIds> by_material = sections();
    for (const ElementSetDef& d : def_.element_sets) {
      if (!std::holds_alternative<element_rule::Material>(d.rule)) continue;
      const std::string& p = resolved_part(d.part, all_parts_);
      if (failed_sections_.count(p) != 0) {
        item_errors_->push_back(
            {p, "element set", d.name,
             item_name("element set", d.name, p) + ": the part's sections failed"});
        continue;
      }
      add_element_set(d, by_material[p]);
    }
    for (const BoundaryDef& b : def_.boundaries) {
      if (part(b.part) != nullptr) model_.boundaries.push_back(boundary(b));
    }
    for (const StepDef& d : def_.steps) model_.steps.push_back(step(d));
    return std::move(model_);
  }

 private:
  PartState* part(const std::string& name) {
    const auto it = state_.find(resolved_part(name, all_parts_));
    return it == state_.end() ? nullptr : &it->second;
  }

  void add_element_set(const ElementSetDef& d, const NamedIds& by_material) {
    PartState* s = part(d.part);
    if (s == nullptr) return;
    const std::string& p = resolved_part(d.part, all_parts_);
    guarded(p, "element set", d.name, [&] {
      std::vector<Index> elements = select_elements(d.rule, model_, s->topology, by_material,
                                                    item_name("element set", d.name, p));
      s->element_sets[d.name] = elements;
      model_.element_sets.push_back({full_name(p, d.name), std::move(elements)});
    });
  }

  // Runs f; with item_errors_, an InputError from it is recorded, not thrown.
  // Returns whether f succeeded.
  template <class F>
  bool guarded(const std::string& part, const char* kind, const std::string& name, F&& f) {
    if (item_errors_ == nullptr) {
      f();
      return true;
    }
    try {
      f();
      return true;
    } catch (const InputError& e) {
      item_errors_->push_back({part, kind, name, e.what()});
      return false;
    }
  }

  // The sections (with the default one), each element's once checked; returns
  // part -> material -> its elements.
  std::map<std::string, NamedIds> sections() {
    std::map<std::string, NamedIds> by_material;
    for (const std::string& name : all_parts_) {
      if (state_.count(name) == 0) continue;
      const size_t sections_before = model_.sections.size();
      NamedIds mine;
      if (guarded(name, "sections", "", [&] { part_sections(name, mine); })) {
        if (!mine.empty()) by_material[name] = std::move(mine);
      } else {
        model_.sections.resize(sections_before);  // a failed part keeps none of its sections
        failed_sections_.insert(name);
      }
    }
    return by_material;
  }

  // One part's sections into model_.sections; material -> its elements into by_material.
  void part_sections(const std::string& name, NamedIds& by_material) {
    PartState& s = state_.at(name);
    const FePart& fp = model_.parts[s.topology.part];
    std::vector<const SectionDef*> defs;
    for (const SectionDef& d : def_.sections)
      if (resolved_part(d.part, all_parts_) == name) defs.push_back(&d);
    if (defs.empty()) {
      if (def_.materials.empty()) return;
      const std::string& m = def_.materials.front().name;
      model_.sections.push_back({full_name(name, std::string(kPartElementsSet)), m});
      by_material[m] = s.element_sets.at(std::string(kPartElementsSet));
      return;
    }
    std::vector<Index> owner(fp.num_elements, -1);  // index into defs
    for (size_t k = 0; k < defs.size(); ++k) {
      const auto set = s.element_sets.find(defs[k]->element_set);
      if (set == s.element_sets.end()) {  // only when that set failed (item_errors_)
        throw InputError(fmt::format("part '{}'", name),
                         fmt::format("section on '{}': the element set was not evaluated",
                                     defs[k]->element_set));
      }
      const std::vector<Index>& elements = set->second;
      for (Index e : elements) {
        Index& o = owner[e - fp.first_element];
        if (o >= 0) {
          throw InputError(fmt::format("part '{}'", name),
                           fmt::format("element {} is in two sections: {} ({}) and {} ({})", e + 1,
                                       defs[o]->element_set, defs[o]->material,
                                       defs[k]->element_set, defs[k]->material));
        }
        o = static_cast<Index>(k);
      }
      std::vector<Index>& m = by_material[defs[k]->material];
      std::vector<Index> merged;
      std::set_union(m.begin(), m.end(), elements.begin(), elements.end(),
                     std::back_inserter(merged));
      m = std::move(merged);
      model_.sections.push_back({full_name(name, defs[k]->element_set), defs[k]->material});
    }
    const auto missing = std::find(owner.begin(), owner.end(), -1);
    if (missing != owner.end()) {
      const auto count = std::count(owner.begin(), owner.end(), -1);
      throw InputError(
          fmt::format("part '{}'", name),
          fmt::format("{} element(s) have no section (e.g. element {}); every element needs "
                      "exactly one (a section over 'elements' covers the whole part)",
                      count, fp.first_element + (missing - owner.begin()) + 1));
    }
  }

  static const std::vector<Index>& node_set(const PartState& s, const std::string& name,
                                            const std::string& where) {
    const auto it = s.node_sets.find(name);
    if (it == s.node_sets.end())
      throw InputError(where, fmt::format("the part has no node set '{}'", name));
    return it->second;
  }

  DisplacementBoundary boundary(const BoundaryDef& b) {
    (void)node_set(*part(b.part), b.node_set, fmt::format("boundary on {}", b.node_set));
    return {full_name(resolved_part(b.part, all_parts_), b.node_set), b.first_dof, b.last_dof,
            b.value};
  }

  Step step(const StepDef& d) {
    Step st;
    st.name = d.name;
    st.nlgeom = d.nlgeom;
    st.time_period = d.time_period;
    st.initial_increment = d.initial_increment;
    st.min_increment = d.min_increment;
    st.max_increments = d.max_increments;
    st.output.displacements = d.output.displacements;
    st.output.reaction_forces = d.output.reaction_forces;
    st.output.stresses = d.output.stresses;
    st.output.strains = d.output.strains;
    for (const BoundaryDef& b : d.boundaries)
      if (part(b.part) != nullptr) st.boundaries.push_back(boundary(b));
    // The constrained sets so far print their U and RF (with totals) to the .dat.
    for (const DisplacementBoundary& b : model_.boundaries) printed_.push_back(b.node_set);
    for (const DisplacementBoundary& b : st.boundaries) printed_.push_back(b.node_set);
    std::sort(printed_.begin(), printed_.end());
    printed_.erase(std::unique(printed_.begin(), printed_.end()), printed_.end());
    st.output.print_node_sets = printed_;
    for (size_t i = 0; i < d.forces.size(); ++i) {
      const ForceDef& f = d.forces[i];
      PartState* s = part(f.part);
      if (s == nullptr) continue;
      const std::string& p = resolved_part(f.part, all_parts_);
      const std::string where =
          fmt::format("step '{}' force {} (on {})", d.name, i + 1, f.node_set);
      NodalForces nf = distribute_force(vec(f.total), node_set(*s, f.node_set, where),
                                        f.distribution, model_, s->topology, where);
      nf.name = fmt::format("{}_force{}", d.name, i + 1);
      nf.node_set = full_name(p, f.node_set);
      st.forces.push_back(std::move(nf));
    }
    for (const PressureDef& pr : d.pressures) {
      if (part(pr.part) == nullptr) continue;
      st.pressures.push_back({full_name(resolved_part(pr.part, all_parts_), pr.surface), pr.value});
    }
    return st;
  }

  const ModelDefinition& def_;
  std::vector<std::string> all_parts_;
  FeModel model_;
  std::map<std::string, PartState> state_;
  std::vector<std::string> printed_;  // node sets constrained in a step so far
  std::vector<ItemError>* item_errors_ = nullptr;
  std::set<std::string> failed_sections_;  // parts whose sections failed (item_errors_)
};

}  // namespace

FeModel evaluate_model(const std::vector<MeshedPart>& parts, const ModelDefinition& definition,
                       const EvaluateOptions& options) {
  return Evaluator(parts, definition, options).run();
}

}  // namespace femesh

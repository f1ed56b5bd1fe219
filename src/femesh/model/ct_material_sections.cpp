// CT material bins into an FE model; see ct_material_sections.hpp.
#include "femesh/model/ct_material_sections.hpp"

#include <algorithm>
#include <set>

#include "femesh/core/error.hpp"

namespace femesh {

void assign_ct_materials(FeModel& model, size_t part, std::span<const std::int32_t> element_bin,
                         const std::vector<MaterialBin>& bins, const CtSectionOptions& options) {
  if (part >= model.parts.size()) {
    throw InputError("part " + std::to_string(part), "no such part in the model");
  }
  const FePart& p = model.parts[part];
  if (static_cast<Index>(element_bin.size()) != p.num_elements) {
    throw InputError("part " + p.name, "has " + std::to_string(p.num_elements) + " elements but " +
                                           std::to_string(element_bin.size()) +
                                           " material ids were given");
  }
  std::vector<std::vector<Index>> members(bins.size());
  for (Index e = 0; e < p.num_elements; ++e) {
    const std::int32_t b = element_bin[e];
    if (b < 0 || static_cast<size_t>(b) >= bins.size()) {
      throw InputError("element " + std::to_string(e + 1),
                       "material id " + std::to_string(b) + " out of range");
    }
    members[b].push_back(p.first_element + e);
  }
  // Drop the part's old sections (those whose set lies wholly inside it).
  auto inside_part = [&](const std::string& set_name) {
    const auto it = std::find_if(model.element_sets.begin(), model.element_sets.end(),
                                 [&](const ElementSet& s) { return s.name == set_name; });
    if (it == model.element_sets.end()) return false;
    return std::all_of(it->elements.begin(), it->elements.end(), [&](Index e) {
      return e >= p.first_element && e < p.first_element + p.num_elements;
    });
  };
  std::erase_if(model.sections, [&](const SolidSection& s) { return inside_part(s.element_set); });

  std::set<std::string> names;
  for (const ElementSet& s : model.element_sets) names.insert(s.name);
  std::set<std::string> material_names;
  for (const ElasticMaterial& m : model.materials) material_names.insert(m.name);
  for (size_t b = 0; b < bins.size(); ++b) {
    if (members[b].empty()) continue;
    const std::string set_name = p.name + "_ct" + std::to_string(b);
    const std::string material_name = set_name + "_mat";
    if (names.count(set_name) != 0)
      throw InputError(set_name, "an element set of that name exists");
    if (material_names.count(material_name) != 0) {
      throw InputError(material_name, "a material of that name exists");
    }
    model.element_sets.push_back({set_name, std::move(members[b])});
    ElasticMaterial m{material_name, bins[b].modulus, bins[b].poisson_ratio, std::nullopt};
    if (options.density) m.density = bins[b].density * options.density_scale;
    model.materials.push_back(std::move(m));
    model.sections.push_back({set_name, material_name});
  }
}

}  // namespace femesh

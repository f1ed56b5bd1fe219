// The complete model as an Abaqus / CalculiX deck; see write_inp_model.hpp.
#include "femesh/io/write_inp_model.hpp"

#include <algorithm>
#include <array>
#include <span>
#include <string>
#include <vector>

#include "femesh/io/inp_lines.hpp"
#include "femesh/io/text_chunks.hpp"
#include "femesh/model/check_fe_model.hpp"

namespace femesh {
namespace {

std::string one_line(std::string s) {
  std::replace_if(
      s.begin(), s.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
  return s;
}

// The ids of a sorted list that fall in [first, first + count).
std::span<const Index> in_range(std::span<const Index> ids, Index first, Index count) {
  const auto b = std::lower_bound(ids.begin(), ids.end(), first);
  const auto e = std::lower_bound(b, ids.end(), first + count);
  return {b, e};
}

// The elements of a surface with face label k (0..5), for each k.
std::array<std::vector<Index>, 6> face_sets(const FeSurface& s) {
  std::array<std::vector<Index>, 6> sets;
  for (const ElementFace& f : s.faces) sets[f.face].push_back(f.element);
  return sets;
}

std::string face_set_name(const FeSurface& s, int k) {
  return s.name + "_S" + std::to_string(k + 1);
}

void append_surface(TextChunks& out, const FeSurface& s,
                    const std::array<std::vector<Index>, 6>& sets) {
  std::string text = "*SURFACE, NAME=" + s.name + ", TYPE=ELEMENT\n";
  for (int k = 0; k < 6; ++k) {
    if (!sets[k].empty()) text += face_set_name(s, k) + ", S" + std::to_string(k + 1) + "\n";
  }
  out.push_back(std::move(text));
}

void append_materials(TextChunks& out, const FeModel& m) {
  std::string text;
  for (const ElasticMaterial& mat : m.materials) {
    text += "*MATERIAL, NAME=" + mat.name + "\n*ELASTIC\n";
    append_inp_number(text, mat.youngs_modulus);
    text += ", ";
    append_inp_number(text, mat.poisson_ratio);
    text += '\n';
    if (mat.density) {
      text += "*DENSITY\n";
      append_inp_number(text, *mat.density);
      text += '\n';
    }
  }
  out.push_back(std::move(text));
}

void append_sections(std::string& text, const std::vector<SolidSection>& sections) {
  for (const SolidSection& s : sections) {
    text += "*SOLID SECTION, ELSET=" + s.element_set + ", MATERIAL=" + s.material + "\n";
  }
}

void append_boundaries(std::string& text, const std::vector<DisplacementBoundary>& boundaries) {
  if (boundaries.empty()) return;
  text += "*BOUNDARY\n";
  for (const DisplacementBoundary& b : boundaries) {
    text += b.node_set + ", " + std::to_string(b.first_dof) + ", " + std::to_string(b.last_dof);
    if (b.value != 0) {
      text += ", ";
      append_inp_number(text, b.value);
    }
    text += '\n';
  }
}

// How a node is named in *CLOAD: its model id (flat) or "<instance>.<local id>".
class NodeLabels {
 public:
  NodeLabels(const FeModel& m, InpForm form) : m_(m), form_(form) {}
  void append(std::string& out, Index node) const {
    if (form_ == InpForm::flat) {
      append_int(out, static_cast<std::int64_t>(node) + 1);
      return;
    }
    const auto p = std::upper_bound(m_.parts.begin(), m_.parts.end(), node,
                                    [](Index n, const FePart& q) { return n < q.first_node; }) -
                   1;
    out += p->name;
    out += "-1.";
    append_int(out, static_cast<std::int64_t>(node - p->first_node) + 1);
  }

 private:
  const FeModel& m_;
  InpForm form_;
};

void append_step(TextChunks& out, const Step& s, const NodeLabels& labels) {
  std::string head = "** Step " + one_line(s.name) + "\n*STEP";
  if (s.nlgeom) head += ", NLGEOM";
  head += ", INC=" + std::to_string(s.max_increments) + "\n*STATIC\n";
  append_inp_number(head, s.initial_increment);
  head += ", ";
  append_inp_number(head, s.time_period);
  head += ", ";
  append_inp_number(head, s.min_increment);
  head += ", ";
  append_inp_number(head, s.time_period);
  head += '\n';
  append_boundaries(head, s.boundaries);
  out.push_back(std::move(head));

  for (const NodalForces& f : s.forces) {
    out.push_back("** Forces " + one_line(f.name) + "\n*CLOAD\n");
    append_in_chunks(out, f.nodes.size(), 90, [&](std::string& text, size_t first, size_t last) {
      for (size_t i = first; i < last; ++i) {
        for (int d = 0; d < 3; ++d) {
          if (f.forces[i][d] == 0) continue;
          labels.append(text, f.nodes[i]);
          text += ", ";
          append_int(text, d + 1);
          text += ", ";
          append_inp_number(text, f.forces[i][d]);
          text += '\n';
        }
      }
    });
  }
  std::string tail;
  if (!s.pressures.empty()) {
    tail += "*DSLOAD\n";
    for (const PressureLoad& p : s.pressures) {
      tail += p.surface + ", P, ";
      append_inp_number(tail, p.pressure);
      tail += '\n';
    }
  }
  const OutputRequests& o = s.output;
  const std::string node_vars = o.displacements && o.reaction_forces ? "U, RF"
                                : o.displacements                    ? "U"
                                : o.reaction_forces                  ? "RF"
                                                                     : "";
  const std::string element_vars = o.stresses && o.strains ? "S, E"
                                   : o.stresses            ? "S"
                                   : o.strains             ? "E"
                                                           : "";
  if (!node_vars.empty()) tail += "*NODE FILE\n" + node_vars + "\n";
  if (!element_vars.empty()) tail += "*EL FILE\n" + element_vars + "\n";
  if (!node_vars.empty()) {
    for (const std::string& n : o.print_node_sets) {
      tail += "*NODE PRINT, NSET=" + n + ", TOTALS=YES\n" + node_vars + "\n";
    }
  }
  if (!element_vars.empty()) {
    for (const std::string& n : o.print_element_sets) {
      tail += "*EL PRINT, ELSET=" + n + "\n" + element_vars + "\n";
    }
  }
  tail += "*END STEP\n";
  out.push_back(std::move(tail));
}

void append_part_elements(TextChunks& out, const FePart& p, Index node_id_offset,
                          Index element_id_offset) {
  out.push_back(std::string("*ELEMENT, TYPE=") + element_type_name(p.element_type) + "\n");
  append_inp_element_lines(out, p.connectivity, nodes_per_element(p.element_type),
                           p.first_element + element_id_offset, node_id_offset);
}

std::string part_comment(const FePart& p) {
  return "** Part " + p.name + ": " + element_type_name(p.element_type) + ", nodes " +
         std::to_string(p.first_node + 1) + ".." + std::to_string(p.first_node + p.num_nodes) +
         ", elements " + std::to_string(p.first_element + 1) + ".." +
         std::to_string(p.first_element + p.num_elements) + "\n";
}

void append_flat(TextChunks& out, const FeModel& m) {
  // One *NODE block for all parts: meshio keeps only the last of several.
  out.push_back("*NODE\n");
  append_inp_node_lines(out, m.nodes, 1);
  for (const FePart& p : m.parts) {
    out.push_back(part_comment(p));
    append_part_elements(out, p, 1, 1);
  }
  for (const NodeSet& s : m.node_sets) append_inp_set(out, "*NSET, NSET=" + s.name, s.nodes, 1);
  for (const ElementSet& s : m.element_sets) {
    append_inp_set(out, "*ELSET, ELSET=" + s.name, s.elements, 1);
  }
  for (const FeSurface& s : m.surfaces) {
    const auto sets = face_sets(s);
    for (int k = 0; k < 6; ++k) {
      if (!sets[k].empty()) append_inp_set(out, "*ELSET, ELSET=" + face_set_name(s, k), sets[k], 1);
    }
    append_surface(out, s, sets);
  }
  append_materials(out, m);
  std::string text;
  append_sections(text, m.sections);
  append_boundaries(text, m.boundaries);
  out.push_back(std::move(text));
}

// The part of every set in part p, with part-local ids, under its own name.
template <class Set, class Ids>
void append_sets_in_part(TextChunks& out, const std::vector<Set>& sets, Ids ids,
                         const char* keyword, Index first, Index count) {
  for (const Set& s : sets) {
    const std::span<const Index> local = in_range(ids(s), first, count);
    if (!local.empty()) append_inp_set(out, keyword + s.name, local, 1 - first);
  }
}

void append_abaqus(TextChunks& out, const FeModel& m) {
  const auto nodes_of = [](const NodeSet& s) { return std::span<const Index>(s.nodes); };
  const auto elements_of = [](const ElementSet& s) { return std::span<const Index>(s.elements); };
  std::vector<std::array<std::vector<Index>, 6>> surface_sets;
  for (const FeSurface& s : m.surfaces) surface_sets.push_back(face_sets(s));

  for (const FePart& p : m.parts) {
    out.push_back(part_comment(p) + "*PART, NAME=" + p.name + "\n");
    out.push_back("*NODE\n");
    append_inp_node_lines(out, std::span<const Vec3>(m.nodes).subspan(p.first_node, p.num_nodes),
                          1);
    append_part_elements(out, p, 1 - p.first_node, 1 - p.first_element);
    append_sets_in_part(out, m.node_sets, nodes_of, "*NSET, NSET=", p.first_node, p.num_nodes);
    append_sets_in_part(out, m.element_sets, elements_of, "*ELSET, ELSET=", p.first_element,
                        p.num_elements);
    std::string text;
    for (const SolidSection& s : m.sections) {
      const auto set = std::find_if(m.element_sets.begin(), m.element_sets.end(),
                                    [&](const ElementSet& e) { return e.name == s.element_set; });
      if (!in_range(set->elements, p.first_element, p.num_elements).empty()) {
        append_sections(text, {s});
      }
    }
    text += "*END PART\n";
    out.push_back(std::move(text));
  }
  std::string text = "*ASSEMBLY, NAME=ASSEMBLY\n";
  for (const FePart& p : m.parts) {
    text += "*INSTANCE, NAME=" + p.name + "-1, PART=" + p.name + "\n*END INSTANCE\n";
  }
  out.push_back(std::move(text));
  for (const FePart& p : m.parts) {
    const std::string instance = ", INSTANCE=" + p.name + "-1";
    for (const NodeSet& s : m.node_sets) {
      const auto local = in_range(s.nodes, p.first_node, p.num_nodes);
      if (!local.empty())
        append_inp_set(out, "*NSET, NSET=" + s.name + instance, local, 1 - p.first_node);
    }
    for (const ElementSet& s : m.element_sets) {
      const auto local = in_range(s.elements, p.first_element, p.num_elements);
      if (!local.empty()) {
        append_inp_set(out, "*ELSET, ELSET=" + s.name + instance, local, 1 - p.first_element);
      }
    }
    for (size_t i = 0; i < m.surfaces.size(); ++i) {
      for (int k = 0; k < 6; ++k) {
        const auto local = in_range(surface_sets[i][k], p.first_element, p.num_elements);
        if (!local.empty()) {
          append_inp_set(out, "*ELSET, ELSET=" + face_set_name(m.surfaces[i], k) + instance, local,
                         1 - p.first_element);
        }
      }
    }
  }
  for (size_t i = 0; i < m.surfaces.size(); ++i)
    append_surface(out, m.surfaces[i], surface_sets[i]);
  out.push_back("*END ASSEMBLY\n");
  append_materials(out, m);
  std::string boundaries;
  append_boundaries(boundaries, m.boundaries);
  out.push_back(std::move(boundaries));
}

}  // namespace

void write_inp_model(const std::filesystem::path& path, const FeModel& model,
                     const InpModelWriteOptions& options) {
  check_fe_model(model, path.string());
  TextChunks out;
  out.push_back("*HEADING\n" +
                (model.heading.empty() ? "femesh FE model" : one_line(model.heading)) +
                "\n** femesh FE model: " + std::to_string(model.parts.size()) + " parts, " +
                std::to_string(model.num_nodes()) + " nodes, " +
                std::to_string(model.num_elements()) + " elements\n");
  if (options.form == InpForm::flat) {
    append_flat(out, model);
  } else {
    append_abaqus(out, model);
  }
  const NodeLabels labels(model, options.form);
  for (const Step& s : model.steps) append_step(out, s, labels);
  write_text_chunks(path, out);
}

}  // namespace femesh

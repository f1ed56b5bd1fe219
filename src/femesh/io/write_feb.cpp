// FEBio 4.0 output of an FE model; see write_feb.hpp.
#include "femesh/io/write_feb.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <span>
#include <string>
#include <vector>

#include "femesh/core/error.hpp"
#include "femesh/io/text_chunks.hpp"
#include "femesh/model/check_fe_model.hpp"
#include "femesh/core/element_faces.hpp"

namespace femesh {
namespace {

struct ElementBlock {
  std::string name;
  const FePart* part;
  std::vector<Index> elements;  // model ids, increasing
  const SolidSection* section;  // null: no domain
};

std::vector<ElementBlock> element_blocks(const FeModel& m) {
  std::vector<const SolidSection*> section_of(m.num_elements(), nullptr);
  std::vector<std::size_t> parts_touched(m.sections.size(), 0);
  for (size_t i = 0; i < m.sections.size(); ++i) {
    const auto set =
        std::find_if(m.element_sets.begin(), m.element_sets.end(),
                     [&](const ElementSet& s) { return s.name == m.sections[i].element_set; });
    for (Index e : set->elements) section_of[e] = &m.sections[i];
    for (const FePart& p : m.parts) {
      const auto b = std::lower_bound(set->elements.begin(), set->elements.end(), p.first_element);
      if (b != set->elements.end() && *b < p.first_element + p.num_elements) ++parts_touched[i];
    }
  }
  std::vector<ElementBlock> blocks;
  for (const FePart& p : m.parts) {
    const size_t first_block = blocks.size();
    for (Index e = p.first_element; e < p.first_element + p.num_elements; ++e) {
      const SolidSection* s = section_of[e];
      auto b = std::find_if(blocks.begin() + static_cast<std::ptrdiff_t>(first_block), blocks.end(),
                            [&](const ElementBlock& x) { return x.section == s; });
      if (b == blocks.end()) {
        std::string name = p.name + "_unassigned";
        if (s != nullptr) {
          name = s->element_set;
          if (parts_touched[static_cast<size_t>(s - m.sections.data())] > 1) name += "_" + p.name;
        }
        blocks.push_back({std::move(name), &p, {}, s});
        b = blocks.end() - 1;
      }
      b->elements.push_back(e);
    }
  }
  return blocks;
}

void append_id_list(TextChunks& out, std::span<const Index> ids) {
  // Comma-separated, 16 a line: FEBio reads any line breaks between commas.
  const size_t per_line = 16, num_lines = (ids.size() + per_line - 1) / per_line;
  append_in_chunks(out, num_lines, 120, [&](std::string& s, size_t first, size_t last) {
    for (size_t l = first; l < last; ++l) {
      for (size_t i = l * per_line; i < std::min(ids.size(), (l + 1) * per_line); ++i) {
        append_int(s, static_cast<std::int64_t>(ids[i]) + 1);
        if (i + 1 < ids.size()) s += ',';
      }
      s += '\n';
    }
  });
}

const char* dof_name(int dof) { return dof == 1 ? "x" : dof == 2 ? "y" : "z"; }

void append_boundaries(std::string& s, const std::vector<DisplacementBoundary>& bcs,
                       const std::string& prefix, const std::string& where) {
  int k = 0;
  for (const DisplacementBoundary& b : bcs) {
    if (b.last_dof > 3) {
      throw InputError(where, "boundary on '" + b.node_set +
                                  "': FEBio solids have no rotational degrees of freedom");
    }
    ++k;
    if (b.value == 0) {
      s += "<bc name=\"" + prefix + "fix" + std::to_string(k) +
           "\" type=\"zero displacement\" node_set=\"" + b.node_set + "\">\n";
      for (int d = 1; d <= 3; ++d) {
        s += std::string("<") + dof_name(d) + "_dof>" +
             (d >= b.first_dof && d <= b.last_dof ? "1" : "0") + "</" + dof_name(d) + "_dof>\n";
      }
      s += "</bc>\n";
      continue;
    }
    for (int d = b.first_dof; d <= b.last_dof; ++d) {
      s += "<bc name=\"" + prefix + "disp" + std::to_string(k) + dof_name(d) +
           "\" type=\"prescribed displacement\" node_set=\"" + b.node_set + "\">\n<dof>" +
           dof_name(d) + "</dof>\n<value lc=\"1\">";
      append_shortest(s, b.value);
      s += "</value>\n<relative>0</relative>\n</bc>\n";
    }
  }
}

void append_control(std::string& s, const Step* step) {
  const double dt = step != nullptr ? step->initial_increment : 1.0;
  const double period = step != nullptr ? step->time_period : 1.0;
  const long steps = std::max(1L, std::lround(period / dt));
  s += "<Control>\n<analysis>STATIC</analysis>\n<time_steps>" + std::to_string(steps) +
       "</time_steps>\n<step_size>";
  append_shortest(s, period / static_cast<double>(steps));
  s += "</step_size>\n<solver "
       "type=\"solid\">\n<symmetric_stiffness>symmetric</symmetric_stiffness>\n"
       "</solver>\n</Control>\n";
}

// A nodal force's nodes sorted and merged (FEBio reads a map by position in
// its node set), with the name of the node set and table written for it.
struct ForceTable {
  std::string name;
  std::vector<Index> nodes;
  std::vector<Vec3> forces;
};

ForceTable force_table(const NodalForces& f, std::string name) {
  std::vector<size_t> order(f.nodes.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](size_t a, size_t b) { return f.nodes[a] < f.nodes[b]; });
  ForceTable t{std::move(name), {}, {}};
  for (size_t i : order) {
    if (!t.nodes.empty() && t.nodes.back() == f.nodes[i]) {
      t.forces.back() += f.forces[i];
    } else {
      t.nodes.push_back(f.nodes[i]);
      t.forces.push_back(f.forces[i]);
    }
  }
  return t;
}

}  // namespace

void write_feb(const std::filesystem::path& path, const FeModel& m) {
  const std::string where = path.string();
  check_fe_model(m, where);
  const std::vector<ElementBlock> blocks = element_blocks(m);
  std::vector<std::vector<ForceTable>> tables(m.steps.size());
  for (size_t s = 0; s < m.steps.size(); ++s) {
    for (size_t k = 0; k < m.steps[s].forces.size(); ++k) {
      tables[s].push_back(force_table(
          m.steps[s].forces[k], "step" + std::to_string(s + 1) + "_force" + std::to_string(k + 1)));
    }
  }

  TextChunks out;
  std::string head =
      "<?xml version=\"1.0\" encoding=\"ISO-8859-1\"?>\n<febio_spec version=\"4.0\">\n"
      "<Module type=\"solid\"/>\n";
  append_control(head, m.steps.empty() ? nullptr : &m.steps.front());
  head += "<Material>\n";
  for (size_t i = 0; i < m.materials.size(); ++i) {
    const ElasticMaterial& mat = m.materials[i];
    head += "<material id=\"" + std::to_string(i + 1) + "\" name=\"" + mat.name +
            "\" type=\"isotropic elastic\">\n<density>";
    append_shortest(head, mat.density.value_or(1.0));
    head += "</density>\n<E>";
    append_shortest(head, mat.youngs_modulus);
    head += "</E>\n<v>";
    append_shortest(head, mat.poisson_ratio);
    head += "</v>\n</material>\n";
  }
  head += "</Material>\n<Mesh>\n";
  out.push_back(std::move(head));

  for (const FePart& p : m.parts) {
    out.push_back("<Nodes name=\"" + p.name + "\">\n");
    append_in_chunks(out, p.num_nodes, 80, [&](std::string& s, size_t first, size_t last) {
      for (size_t i = first; i < last; ++i) {
        const Index n = p.first_node + static_cast<Index>(i);
        s += "<node id=\"";
        append_int(s, static_cast<std::int64_t>(n) + 1);
        s += "\">";
        for (int d = 0; d < 3; ++d) {
          if (d > 0) s += ',';
          append_shortest(s, m.nodes[n][d]);
        }
        s += "</node>\n";
      }
    });
    out.push_back("</Nodes>\n");
  }
  for (const ElementBlock& b : blocks) {
    const int k = nodes_per_element(b.part->element_type);
    out.push_back("<Elements type=\"" + std::string(k == 20 ? "hex20" : "hex8") + "\" name=\"" +
                  b.name + "\">\n");
    append_in_chunks(
        out, b.elements.size(), 12 + 9 * k, [&](std::string& s, size_t first, size_t last) {
          for (size_t i = first; i < last; ++i) {
            const Index e = b.elements[i];
            const Index* c =
                b.part->connectivity.data() + static_cast<size_t>(e - b.part->first_element) * k;
            s += "<elem id=\"";
            append_int(s, static_cast<std::int64_t>(e) + 1);
            s += "\">";
            for (int a = 0; a < k; ++a) {
              if (a > 0) s += ',';
              append_int(s, static_cast<std::int64_t>(c[a]) + 1);
            }
            s += "</elem>\n";
          }
        });
    out.push_back("</Elements>\n");
  }
  for (const NodeSet& s : m.node_sets) {
    out.push_back("<NodeSet name=\"" + s.name + "\">\n");
    append_id_list(out, s.nodes);
    out.push_back("</NodeSet>\n");
  }
  for (const auto& step_tables : tables) {
    for (const ForceTable& t : step_tables) {
      out.push_back("<NodeSet name=\"" + t.name + "\">\n");
      append_id_list(out, t.nodes);
      out.push_back("</NodeSet>\n");
    }
  }
  for (const FeSurface& surf : m.surfaces) {
    std::string s = "<Surface name=\"" + surf.name + "\">\n";
    Index id = 0;
    for (const ElementFace& f : surf.faces) {
      const FePart& p =
          *(std::upper_bound(m.parts.begin(), m.parts.end(), f.element,
                             [](Index x, const FePart& q) { return x < q.first_element; }) -
            1);
      const int k = nodes_per_element(p.element_type);
      const Index* c = p.connectivity.data() + static_cast<size_t>(f.element - p.first_element) * k;
      s += k == 20 ? "<quad8 id=\"" : "<quad4 id=\"";
      append_int(s, ++id);
      s += "\">";
      for (int i = 0; i < (k == 20 ? 8 : 4); ++i) {
        if (i > 0) s += ',';
        append_int(s, static_cast<std::int64_t>(i < 4 ? c[kFaceCorners[f.face][i]]
                                                      : c[kFaceMidEdges[f.face][i - 4]]) +
                          1);
      }
      s += k == 20 ? "</quad8>\n" : "</quad4>\n";
    }
    s += "</Surface>\n";
    out.push_back(std::move(s));
  }
  for (const ElementSet& s : m.element_sets) {
    out.push_back("<ElementSet name=\"" + s.name + "\">\n");
    append_id_list(out, s.elements);
    out.push_back("</ElementSet>\n");
  }
  std::string tail = "</Mesh>\n<MeshDomains>\n";
  for (const ElementBlock& b : blocks) {
    if (b.section != nullptr) {
      tail += "<SolidDomain name=\"" + b.name + "\" mat=\"" + b.section->material + "\"/>\n";
    }
  }
  tail += "</MeshDomains>\n";
  out.push_back(std::move(tail));

  bool any_table = false;
  for (const auto& t : tables) any_table = any_table || !t.empty();
  if (any_table) {
    out.push_back("<MeshData>\n");
    for (const auto& step_tables : tables) {
      for (const ForceTable& t : step_tables) {
        out.push_back("<NodeData name=\"" + t.name + "\" node_set=\"" + t.name +
                      "\" data_type=\"vec3\">\n");
        append_in_chunks(out, t.nodes.size(), 70, [&](std::string& s, size_t first, size_t last) {
          for (size_t i = first; i < last; ++i) {
            s += "<node lid=\"";
            append_int(s, static_cast<std::int64_t>(i) + 1);
            s += "\">";
            for (int d = 0; d < 3; ++d) {
              if (d > 0) s += ',';
              append_shortest(s, t.forces[i][d]);
            }
            s += "</node>\n";
          }
        });
        out.push_back("</NodeData>\n");
      }
    }
    out.push_back("</MeshData>\n");
  }

  tail = "<Boundary>\n";
  append_boundaries(tail, m.boundaries, "", where);
  tail += "</Boundary>\n";
  if (!m.steps.empty()) tail += "<Step>\n";
  for (size_t si = 0; si < m.steps.size(); ++si) {
    const Step& st = m.steps[si];
    const std::string prefix = "step" + std::to_string(si + 1) + "_";
    tail += "<step id=\"" + std::to_string(si + 1) + "\" name=\"" + prefix + "static\">\n";
    append_control(tail, &st);
    tail += "<Boundary>\n";
    append_boundaries(tail, st.boundaries, prefix, where);
    tail += "</Boundary>\n<Loads>\n";
    for (const ForceTable& t : tables[si]) {
      tail += "<nodal_load name=\"" + t.name + "\" type=\"nodal_force\" node_set=\"" + t.name +
              "\">\n<value lc=\"1\" type=\"map\">" + t.name + "</value>\n</nodal_load>\n";
    }
    int k = 0;
    for (const PressureLoad& p : st.pressures) {
      tail += "<surface_load name=\"" + prefix + "pressure" + std::to_string(++k) +
              "\" type=\"pressure\" surface=\"" + p.surface + "\">\n<pressure lc=\"1\">";
      append_shortest(tail, p.pressure);
      tail +=
          "</pressure>\n<linear>0</linear>\n<symmetric_stiffness>1</symmetric_stiffness>\n"
          "</surface_load>\n";
    }
    tail += "</Loads>\n</step>\n";
  }
  if (!m.steps.empty()) tail += "</Step>\n";
  tail +=
      "<LoadData>\n<load_controller id=\"1\" name=\"ramp\" type=\"loadcurve\">\n"
      "<interpolate>LINEAR</interpolate>\n<points>\n<pt>0,0</pt>\n<pt>1,1</pt>\n</points>\n"
      "</load_controller>\n</LoadData>\n<Output>\n<plotfile type=\"febio\">\n"
      "<var type=\"displacement\"/>\n<var type=\"stress\"/>\n<var type=\"reaction forces\"/>\n"
      "</plotfile>\n</Output>\n</febio_spec>\n";
  out.push_back(std::move(tail));
  write_text_chunks(path, out);
}

}  // namespace femesh

// Checks of an FeModel before writing; see check_fe_model.hpp.
#include "femesh/model/check_fe_model.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "femesh/core/error.hpp"
#include "femesh/model/add_part.hpp"

namespace femesh {
namespace {

class Checker {
 public:
  Checker(const FeModel& m, std::string where) : m_(m), where_(std::move(where)) {}

  [[noreturn]] void fail(const std::string& item, const std::string& reason) const {
    throw InputError(where_, item + ": " + reason);
  }

  void name(const std::string& item, const std::string& n, std::set<std::string>& seen) const {
    if (!is_valid_model_name(n)) {
      fail(item, "the name must be letters, digits and '_', starting with a letter");
    }
    if (!seen.insert(n).second) fail(item, "the name is used twice");
  }

  void ids(const std::string& item, const std::vector<Index>& v, Index count) const {
    if (v.empty()) fail(item, "is empty");
    for (size_t i = 0; i < v.size(); ++i) {
      if (v[i] < 0 || v[i] >= count) {
        fail(item, "index " + std::to_string(v[i]) + " is outside 0.." + std::to_string(count - 1));
      }
      if (i > 0 && v[i] <= v[i - 1]) fail(item, "indices are not sorted and unique");
    }
  }

  void finite(const std::string& item, double x) const {
    if (!std::isfinite(x)) fail(item, "has a non-finite value");
  }

  void parts() const {
    std::set<std::string> seen;
    Index node = 0, element = 0;
    for (const FePart& p : m_.parts) {
      const std::string item = "part '" + p.name + "'";
      name(item, p.name, seen);
      if (p.first_node != node || p.first_element != element || p.num_nodes < 0 ||
          p.num_elements < 0) {
        fail(item, "its node or element range does not follow the previous part's");
      }
      node += p.num_nodes;
      element += p.num_elements;
      const size_t k = static_cast<size_t>(nodes_per_element(p.element_type));
      if (p.connectivity.size() != k * static_cast<size_t>(p.num_elements)) {
        fail(item, "connectivity has " + std::to_string(p.connectivity.size()) + " entries for " +
                       std::to_string(p.num_elements) + " elements of " + std::to_string(k) +
                       " nodes");
      }
      for (Index n : p.connectivity) {
        if (n < p.first_node || n >= p.first_node + p.num_nodes) {
          fail(item, "an element refers to node index " + std::to_string(n) +
                         " outside the part's nodes");
        }
      }
      if (!p.element_block.empty() &&
          p.element_block.size() != static_cast<size_t>(p.num_elements)) {
        fail(item, "element_block has " + std::to_string(p.element_block.size()) + " entries");
      }
    }
    if (node != m_.num_nodes()) {
      fail("model", "the parts hold " + std::to_string(node) + " nodes of " +
                        std::to_string(m_.num_nodes()));
    }
    for (size_t i = 0; i < m_.nodes.size(); ++i) {
      if (!m_.nodes[i].allFinite())
        fail("node " + std::to_string(i + 1), "has a non-finite coordinate");
    }
  }

  void sets() {
    std::set<std::string> seen;
    for (const NodeSet& s : m_.node_sets) {
      const std::string item = "node set '" + s.name + "'";
      name(item, s.name, seen);
      ids(item, s.nodes, m_.num_nodes());
      node_sets_.insert(s.name);
    }
    seen.clear();
    for (const ElementSet& s : m_.element_sets) {
      const std::string item = "element set '" + s.name + "'";
      name(item, s.name, seen);
      ids(item, s.elements, m_.num_elements());
      element_sets_.insert(s.name);
    }
    seen.clear();
    for (const FeSurface& s : m_.surfaces) {
      const std::string item = "surface '" + s.name + "'";
      name(item, s.name, seen);
      if (s.faces.empty()) fail(item, "is empty");
      for (size_t i = 0; i < s.faces.size(); ++i) {
        const ElementFace& f = s.faces[i];
        if (f.element < 0 || f.element >= m_.num_elements() || f.face > 5) {
          fail(item, "face (" + std::to_string(f.element) + ", " + std::to_string(f.face) +
                         ") is not an element face of the model");
        }
        if (i > 0 && !(s.faces[i - 1].element < f.element ||
                       (s.faces[i - 1].element == f.element && s.faces[i - 1].face < f.face))) {
          fail(item, "faces are not sorted and unique");
        }
      }
      for (int face = 1; face <= 6; ++face) {
        if (element_sets_.count(s.name + "_S" + std::to_string(face)) != 0) {
          fail(item, "its face set name '" + s.name + "_S" + std::to_string(face) +
                         "' is already an element set");
        }
      }
      surfaces_.insert(s.name);
    }
  }

  void materials_and_sections() {
    std::set<std::string> seen;
    for (const ElasticMaterial& mat : m_.materials) {
      const std::string item = "material '" + mat.name + "'";
      name(item, mat.name, seen);
      if (!(mat.youngs_modulus > 0) || !std::isfinite(mat.youngs_modulus)) {
        fail(item, "Young's modulus must be positive");
      }
      if (!(mat.poisson_ratio > -1 && mat.poisson_ratio < 0.5)) {
        fail(item, "Poisson's ratio must be in (-1, 0.5)");
      }
      if (mat.density && !(*mat.density > 0 && std::isfinite(*mat.density))) {
        fail(item, "the density must be positive");
      }
    }
    std::vector<std::uint8_t> has_section(m_.num_elements(), 0);
    for (const SolidSection& s : m_.sections) {
      const std::string item = "section of element set '" + s.element_set + "'";
      if (seen.count(s.material) == 0) fail(item, "no material '" + s.material + "'");
      const auto set = std::find_if(m_.element_sets.begin(), m_.element_sets.end(),
                                    [&](const ElementSet& e) { return e.name == s.element_set; });
      if (set == m_.element_sets.end()) fail(item, "no such element set");
      for (Index e : set->elements) {
        if (has_section[e]++ != 0) {
          fail(item, "element " + std::to_string(e + 1) + " already has a section");
        }
      }
    }
  }

  void boundary(const std::string& item, const DisplacementBoundary& b) const {
    if (node_sets_.count(b.node_set) == 0) fail(item, "no node set '" + b.node_set + "'");
    if (b.first_dof < 1 || b.last_dof > 6 || b.first_dof > b.last_dof) {
      fail(item, "degrees of freedom " + std::to_string(b.first_dof) + ".." +
                     std::to_string(b.last_dof) + " are not within 1..6");
    }
    finite(item, b.value);
  }

  void steps() const {
    for (const DisplacementBoundary& b : m_.boundaries)
      boundary("boundary on '" + b.node_set + "'", b);
    for (const Step& s : m_.steps) {
      const std::string step = "step '" + s.name + "'";
      if (!(s.initial_increment > 0 && s.initial_increment <= s.time_period) ||
          !(s.min_increment > 0) || s.max_increments < 1) {
        fail(step,
             "needs 0 < initial_increment <= time_period, min_increment > 0, "
             "max_increments >= 1");
      }
      for (const DisplacementBoundary& b : s.boundaries) {
        boundary(step + ", boundary on '" + b.node_set + "'", b);
      }
      for (const NodalForces& f : s.forces) {
        const std::string item = step + ", forces '" + f.name + "'";
        if (f.nodes.size() != f.forces.size()) fail(item, "needs one force per node");
        for (size_t i = 0; i < f.nodes.size(); ++i) {
          if (f.nodes[i] < 0 || f.nodes[i] >= m_.num_nodes()) fail(item, "a node is out of range");
          if (!f.forces[i].allFinite()) fail(item, "has a non-finite value");
        }
      }
      for (const PressureLoad& p : s.pressures) {
        const std::string item = step + ", pressure on '" + p.surface + "'";
        if (surfaces_.count(p.surface) == 0) fail(item, "no such surface");
        finite(item, p.pressure);
      }
      for (const std::string& n : s.output.print_node_sets) {
        if (node_sets_.count(n) == 0) fail(step, "no node set '" + n + "' to print");
      }
      for (const std::string& n : s.output.print_element_sets) {
        if (element_sets_.count(n) == 0) fail(step, "no element set '" + n + "' to print");
      }
    }
  }

 private:
  const FeModel& m_;
  std::string where_;
  std::set<std::string> node_sets_, element_sets_, surfaces_;
};

}  // namespace

const char* element_type_name(ElementType type) {
  switch (type) {
    case ElementType::C3D8:
      return "C3D8";
    case ElementType::C3D8R:
      return "C3D8R";
    case ElementType::C3D8I:
      return "C3D8I";
    case ElementType::C3D20:
      return "C3D20";
    case ElementType::C3D20R:
      return "C3D20R";
  }
  return "C3D8";
}

void check_fe_model(const FeModel& model, const std::string& where) {
  Checker c(model, where);
  c.parts();
  c.sets();
  c.materials_and_sections();
  c.steps();
}

}  // namespace femesh

// Appending a hex mesh as a part of an FE model; see add_part.hpp.
#include "femesh/model/add_part.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

#include "femesh/core/error.hpp"
#include "femesh/core/element_faces.hpp"

namespace femesh {
namespace {

void check_input(const FeModel& model, const HexMesh& mesh, const AddPartOptions& options) {
  const std::string where = "part '" + options.name + "'";
  if (!is_valid_model_name(options.name)) {
    throw InputError(where, "the name must be letters, digits and '_', starting with a letter");
  }
  for (const FePart& p : model.parts) {
    if (p.name == options.name) throw InputError(where, "the model already has a part so named");
  }
  if (mesh.hexes.empty()) throw InputError(where, "the mesh has no elements");
  if (!mesh.node_on_surface.empty() && mesh.node_on_surface.size() != mesh.nodes.size()) {
    throw InputError(where, "node_on_surface has " + std::to_string(mesh.node_on_surface.size()) +
                                " entries for " + std::to_string(mesh.nodes.size()) + " nodes");
  }
  if (!mesh.hex_block.empty() && mesh.hex_block.size() != mesh.hexes.size()) {
    throw InputError(where, "hex_block has " + std::to_string(mesh.hex_block.size()) +
                                " entries for " + std::to_string(mesh.hexes.size()) + " hexes");
  }
  for (size_t h = 0; h < mesh.hexes.size(); ++h) {
    for (Index n : mesh.hexes[h]) {
      if (n < 0 || n >= mesh.num_nodes()) {
        throw InputError(where, "hex " + std::to_string(h) + " refers to node index " +
                                    std::to_string(n) + " outside the " +
                                    std::to_string(mesh.nodes.size()) + " nodes");
      }
    }
  }
  if (options.whole_part_sets) {
    for (const char* suffix : {"_nodes", "_surface_nodes"}) {
      const std::string n = options.name + suffix;
      for (const NodeSet& s : model.node_sets) {
        if (s.name == n) throw InputError(where, "the model already has a node set '" + n + "'");
      }
    }
    const std::string e = options.name + "_elements", b = options.name + "_boundary";
    for (const ElementSet& s : model.element_sets) {
      if (s.name == e) throw InputError(where, "the model already has an element set '" + e + "'");
    }
    for (const FeSurface& s : model.surfaces) {
      if (s.name == b) throw InputError(where, "the model already has a surface '" + b + "'");
    }
  }
}

std::vector<Hex> part_corners(const FeModel& model, Index part) {
  const FePart& p = model.parts[part];
  const int k = nodes_per_element(p.element_type);
  std::vector<Hex> hexes(p.num_elements);
  for (Index e = 0; e < p.num_elements; ++e) {
    std::copy_n(p.connectivity.begin() + static_cast<std::ptrdiff_t>(e) * k, 8, hexes[e].begin());
  }
  return hexes;
}

}  // namespace

bool is_valid_model_name(const std::string& name) {
  if (name.empty() || std::isalpha(static_cast<unsigned char>(name[0])) == 0) return false;
  return std::all_of(name.begin(), name.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_';
  });
}

NodeSet part_node_set(const FeModel& model, Index part, std::string name) {
  const FePart& p = model.parts.at(part);
  NodeSet s{std::move(name), std::vector<Index>(p.num_nodes)};
  std::iota(s.nodes.begin(), s.nodes.end(), p.first_node);
  return s;
}

ElementSet part_element_set(const FeModel& model, Index part, std::string name) {
  const FePart& p = model.parts.at(part);
  ElementSet s{std::move(name), std::vector<Index>(p.num_elements)};
  std::iota(s.elements.begin(), s.elements.end(), p.first_element);
  return s;
}

FeSurface part_boundary_surface(const FeModel& model, Index part, std::string name) {
  return {std::move(name),
          boundary_element_faces(part_corners(model, part), model.parts.at(part).first_element)};
}

AddedPart add_part(FeModel& model, const HexMesh& mesh, const AddPartOptions& options) {
  check_input(model, mesh, options);
  const bool quadratic = nodes_per_element(options.element_type) == 20;
  AddedPart added;
  added.part = static_cast<Index>(model.parts.size());

  FePart p;
  p.name = options.name;
  p.element_type = options.element_type;
  p.first_node = model.num_nodes();
  p.first_element = model.num_elements();
  p.num_elements = mesh.num_hexes();
  p.element_block = mesh.hex_block;
  const Index offset = p.first_node;
  const int k = nodes_per_element(options.element_type);
  p.connectivity.resize(static_cast<size_t>(k) * mesh.hexes.size());
  if (quadratic) added.quadratic = quadratic_hexes(mesh, options.surface, options.quadratic);
  const Index edge_offset = offset + mesh.num_nodes();
  for (size_t h = 0; h < mesh.hexes.size(); ++h) {
    Index* c = p.connectivity.data() + h * k;
    for (int a = 0; a < 8; ++a) c[a] = mesh.hexes[h][a] + offset;
    if (quadratic) {
      for (int e = 0; e < 12; ++e) c[8 + e] = added.quadratic.hex_edges[h][e] + edge_offset;
    }
  }
  model.nodes.insert(model.nodes.end(), mesh.nodes.begin(), mesh.nodes.end());
  model.nodes.insert(model.nodes.end(), added.quadratic.edge_nodes.begin(),
                     added.quadratic.edge_nodes.end());
  p.num_nodes = model.num_nodes() - p.first_node;

  // Surface nodes: the mesh's, and the mid-edge nodes between two of them.
  std::vector<Index> surface_nodes;
  if (options.whole_part_sets && !mesh.node_on_surface.empty()) {
    std::vector<std::uint8_t> on(p.num_nodes, 0);
    std::copy(mesh.node_on_surface.begin(), mesh.node_on_surface.end(), on.begin());
    if (quadratic) {
      for (size_t h = 0; h < mesh.hexes.size(); ++h) {
        for (int e = 0; e < 12; ++e) {
          if (mesh.node_on_surface[mesh.hexes[h][kHexEdgeCorners[e][0]]] != 0 &&
              mesh.node_on_surface[mesh.hexes[h][kHexEdgeCorners[e][1]]] != 0) {
            on[mesh.num_nodes() + added.quadratic.hex_edges[h][e]] = 1;
          }
        }
      }
    }
    for (Index i = 0; i < p.num_nodes; ++i) {
      if (on[i] != 0) surface_nodes.push_back(i + offset);
    }
  }
  added.quadratic.edge_nodes = {};
  added.quadratic.hex_edges = {};
  model.parts.push_back(std::move(p));

  if (options.whole_part_sets) {
    model.node_sets.push_back(part_node_set(model, added.part, options.name + "_nodes"));
    if (!surface_nodes.empty()) {
      model.node_sets.push_back({options.name + "_surface_nodes", std::move(surface_nodes)});
    }
    model.element_sets.push_back(part_element_set(model, added.part, options.name + "_elements"));
    model.surfaces.push_back(part_boundary_surface(model, added.part, options.name + "_boundary"));
  }
  return added;
}

}  // namespace femesh

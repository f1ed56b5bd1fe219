// See distribute_force.hpp.
#include "femesh/model/distribute_force.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "femesh/core/error.hpp"

namespace femesh {

std::vector<double> tributary_areas(const FeModel& model, const PartTopology& part) {
  const FePart& p = model.parts[part.part];
  std::vector<double> area(p.num_nodes, 0.0);
  std::array<Index, 8> nodes{};
  for (const ElementFace& f : part.boundary_faces) {
    const int n = element_face_nodes(p, f.element - p.first_element, f.face, nodes);
    const Vec3& x0 = model.nodes[nodes[0]];
    const Vec3& x1 = model.nodes[nodes[1]];
    const Vec3& x2 = model.nodes[nodes[2]];
    const Vec3& x3 = model.nodes[nodes[3]];
    const double a = 0.5 * (x2 - x0).cross(x3 - x1).norm();
    for (int i = 0; i < n; ++i) area[nodes[i] - p.first_node] += a / n;
  }
  return area;
}

NodalForces distribute_force(const Vec3& total, const std::vector<Index>& nodes,
                             ForceDistribution distribution, const FeModel& model,
                             const PartTopology& part, const std::string& where) {
  if (nodes.empty()) throw InputError(where, "the node set is empty");
  const FePart& p = model.parts[part.part];
  std::vector<double> weight(nodes.size(), 1.0);
  if (distribution == ForceDistribution::area) {
    const std::vector<double> area = tributary_areas(model, part);
    Index inside = 0, first_inside = -1;
    for (size_t i = 0; i < nodes.size(); ++i) {
      const Index local = nodes[i] - p.first_node;
      weight[i] = area[local];
      if (part.node_on_boundary[local] == 0) {
        if (inside++ == 0) first_inside = local;
      }
    }
    if (inside > 0) {
      throw InputError(where, fmt::format("a force by area needs nodes on the boundary, but {} "
                                          "node(s) of the set are inside part '{}' (e.g. node {}); "
                                          "select surface nodes only",
                                          inside, p.name, first_inside + 1));
    }
  }
  double sum = 0;
  for (double w : weight) sum += w;
  if (!(sum > 0)) throw InputError(where, "the nodes' boundary area is zero");
  NodalForces out;
  out.nodes = nodes;
  out.forces.resize(nodes.size());
  const size_t heaviest =
      static_cast<size_t>(std::max_element(weight.begin(), weight.end()) - weight.begin());
  Vec3 rest = Vec3::Zero();
  for (size_t i = 0; i < nodes.size(); ++i) {
    if (i == heaviest) continue;
    out.forces[i] = total * (weight[i] / sum);
    rest += out.forces[i];
  }
  out.forces[heaviest] = total - rest;
  return out;
}

}  // namespace femesh

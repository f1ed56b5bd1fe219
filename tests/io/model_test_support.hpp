// A small complete FE model for the writer tests: two parts (a 3x2x2 C3D8
// grid and a 2x2x2 C3D20 grid beside it), whole-part sets, a node set that is
// not a range, a surface, a material, sections, a boundary and a step with
// nodal forces and a pressure.
#pragma once

#include "femesh/model/add_part.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh::test {

inline FeModel two_part_model() {
  FeModel m;
  m.heading = "two parts\nfor the writers";
  add_part(m, structured_hex_grid(3, 2, 2), {.name = "left"});
  add_part(m, structured_hex_grid(2, 2, 2, {.origin = Vec3(5, 0, 0)}),
           {.name = "right", .element_type = ElementType::C3D20});
  NodeSet fixed{"fixed", {}};
  for (Index n = 0; n < m.parts[0].num_nodes; ++n) {
    if (m.nodes[n].x() == 0) fixed.nodes.push_back(n);
  }
  m.node_sets.push_back(fixed);
  m.materials.push_back({"bone", 17000, 0.3, 1.9e-9});
  m.materials.push_back({"implant", 110000, 0.34, std::nullopt});
  m.sections.push_back({"left_elements", "bone"});
  m.sections.push_back({"right_elements", "implant"});
  m.boundaries.push_back({"fixed", 1, 3, 0});
  Step s;
  s.name = "load";
  const FePart& right = m.parts[1];
  s.forces.push_back({"pull",
                      "right_nodes",
                      {right.first_node, right.first_node + 1},
                      {Vec3(1.5, 0, -2), Vec3(0, 0.25, 0)}});
  s.pressures.push_back({"left_boundary", 0.5});
  s.boundaries.push_back({"right_surface_nodes", 3, 3, -0.01});
  s.output.print_node_sets = {"fixed"};
  m.steps.push_back(s);
  return m;
}

}  // namespace femesh::test

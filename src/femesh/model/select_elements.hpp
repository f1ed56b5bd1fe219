// Element sets of a meshed part, by rule (model_definition.hpp's element_rule).
//
// Blocks: the elements meshed from these building blocks (FePart::element_block).
// Box: the elements whose centroid (mean of the 8 corners) is inside, or with
// all_nodes, whose every node is inside (bounds included). Material: the
// elements assigned that material (`by_material`: material name -> model
// element ids, sorted; the caller evaluates the sections first).
// Output: model element ids, sorted, unique, non-empty.
// Errors (InputError, where = `where`): an empty selection, naming the rule;
// a block id the part does not have.
// Cost: O(#part elements), in parallel (oneTBB) for a box.
#pragma once

#include <string>
#include <vector>

#include "femesh/model/model_definition.hpp"
#include "femesh/model/part_topology.hpp"
#include "femesh/model/select_nodes.hpp"

namespace femesh {

std::vector<Index> select_elements(const ElementSetRule& rule, const FeModel& model,
                                   const PartTopology& part, const NamedIds& by_material,
                                   const std::string& where);

}  // namespace femesh

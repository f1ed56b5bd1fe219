// Node sets of a meshed part, by rule (model_definition.hpp's node_rule).
//
// Every rule selects among the part's nodes (corner and, for 20-node elements,
// mid-edge nodes): BlockFace, the nodes of the element faces on an exterior
// block face; Box and Sphere, the nodes inside (bounds included), with
// surface_only the ones on the part's boundary too; Nearest, the one node
// nearest the point (lowest id on ties); Ids, the 1-based part-local ids
// given; Union and Difference, of sets of the same part evaluated before
// (`earlier`: local set name -> its model node ids, sorted).
// Output: model node ids, sorted, unique, non-empty.
// Errors (InputError, where = `where`, the caller's name of the set): an empty
// selection (naming the rule), a node id out of the part's range, an unknown
// earlier set, a block face that is not exterior.
// Cost: O(#part nodes), in parallel (oneTBB) for the geometric rules.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "femesh/model/model_definition.hpp"
#include "femesh/model/part_topology.hpp"

namespace femesh {

using NamedIds = std::map<std::string, std::vector<Index>>;

std::vector<Index> select_nodes(const NodeSetRule& rule, const FeModel& model,
                                const PartTopology& part, const NamedIds& earlier,
                                const std::string& where);

}  // namespace femesh

// Checks a model definition against a project's parts, before any meshing.
//
// check_model_definition throws InputError on the first problem, its where()
// naming the item ("node set 'fixed' of part 'phalanx'", "material 'bone'",
// "step 'load' force 1") and its reason what is wrong:
//   a name that is not a valid name (letters, digits, '_', starting with a
//   letter) or reserved ("all"); a duplicate name (sets and surfaces within a
//   part, materials, steps); an unknown part; an unknown set, surface or
//   material (the reason lists the known ones); a set of another part (a load
//   on part B's set while naming part A); a union or difference of sets not
//   defined before it; a box with min > max; a sphere radius <= 0; a node id
//   < 1; a degree of freedom outside 1..3 or first > last; E <= 0 or nu outside
//   (-1, 0.5) or a density <= 0; a non-finite number; step increments out of
//   order; and with for_solving, a step with nothing in it.
// Selections that are empty on the mesh are found by evaluate_model.
// Cost: O(#items log #items).
#pragma once

#include <string>
#include <vector>

#include "femesh/model/model_definition.hpp"

namespace femesh {

struct ModelCheckOptions {
  // Also refuse steps without boundaries or loads (a solver deck is about to
  // be written). Off while a model is being defined step by step.
  bool for_solving = false;
};

// part_names: the project's parts in order (at least one).
void check_model_definition(const ModelDefinition& model,
                            const std::vector<std::string>& part_names,
                            const ModelCheckOptions& options = {});

// The part an item refers to: `part`, or the first part when it is "".
const std::string& resolved_part(const std::string& part,
                                 const std::vector<std::string>& part_names);

// How errors name an item of a part: "node set 'fixed' of part 'phalanx'".
std::string item_name(const std::string& kind, const std::string& name, const std::string& part);

}  // namespace femesh

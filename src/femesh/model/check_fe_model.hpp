// Checking an FeModel before it is written: every writer (io/write_inp_model,
// write_feb, write_msh, write_model_vtu) calls this first, so that a bad model
// gives one error naming the item instead of a deck the solver rejects.
//
// Checks: parts tile the node and element arrays in order, connectivity in the
// part's own node range, element_block sized; coordinates finite; names valid
// (letters, digits, '_', starting with a letter) and unique in their kind;
// sets non-empty, sorted, unique, in range; surface faces sorted, unique, face
// 0..5; the face element sets a writer derives (<surface>_S1..S6) do not clash
// with element sets; materials E > 0, -1 < nu < 0.5, finite density; sections
// name an existing set and material, and no element has two sections;
// boundaries, loads and print requests name existing sets and surfaces, dofs
// 1..6 with first <= last, finite values; forces one per node; increments
// 0 < initial <= period, max_increments >= 1.
// Throws InputError(where, "<item>: <reason>"). Cost: O(model size).
#pragma once

#include <string>

#include "femesh/model/fe_model.hpp"

namespace femesh {

void check_fe_model(const FeModel& model, const std::string& where);

// "C3D8", "C3D20R", ...: the Abaqus name of an element type.
const char* element_type_name(ElementType type);

}  // namespace femesh

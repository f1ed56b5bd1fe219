// A model definition evaluated on meshed parts: the FeModel the writers format.
//
// Each part is appended by add_part (its element type; C3D20 mid-edge nodes on
// its surface when one is given), with its whole-part sets <part>_nodes,
// <part>_surface_nodes, <part>_elements and surface <part>_boundary. Then, per
// part, in the definition's order: node sets, element sets (except by
// material), surfaces; sections; element sets by material; then boundaries
// and steps (a total force becomes nodal forces, distribute_force.hpp). Every
// set and surface is named "<part>_<name>". Each step prints (to the solver's
// .dat, with totals) U and RF of every node set constrained so far, so that a
// deck's reaction forces can be read without its binary results.
//
// Sections: every element gets exactly one. A part that no section names gets
// the definition's first material on <part>_elements (so a one-material model
// needs no section); with no material in the definition the model has no
// sections (a mesh with sets, for writers that need no material). A part with
// sections must cover each element once: an element in no section or in two
// is an InputError naming the part, the element (1-based model id) and the
// sections.
//
// parts may be a subset of the project's parts (options.all_parts names them
// all, for resolving "" to the first part): items of parts not given are
// skipped, so an edit can check its selection by meshing its own part only.
//
// Errors (InputError): check_model_definition's, then an empty selection or
// a bad block face, naming the set ("node set 'fixed' of part 'phalanx'").
// Cost: O(#N + #E log #E) plus the selections (each O(#part nodes)).
#pragma once

#include <string>
#include <vector>

#include "femesh/mesh/generate_multiblock_mesh.hpp"
#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/surface_constraint.hpp"
#include "femesh/model/fe_model.hpp"
#include "femesh/model/model_definition.hpp"

namespace femesh {

// A meshed part; the pointers are views that must outlive the call.
struct MeshedPart {
  std::string name;
  ElementType element_type = ElementType::C3D8;
  const HexMesh* mesh = nullptr;                  // required
  std::vector<ExteriorBlockFace> exterior_faces;  // from meshing (block face rules)
  const SurfaceConstraint* surface = nullptr;     // optional: C3D20 mid-edge nodes onto it
};

// A set or surface that could not be evaluated (EvaluateOptions::item_errors).
struct ItemError {
  std::string part;     // the part's name
  std::string kind;     // "node set", "element set", "surface" or "sections"
  std::string name;     // the item's local name ("" for sections)
  std::string message;  // the InputError, "where: reason"
};

struct EvaluateOptions {
  std::vector<std::string> all_parts;  // the project's parts in order; empty: those given
  bool for_solving = false;            // check_model_definition's option
  std::string heading;                 // FeModel::heading
  // When set, a node set, element set or surface whose selection fails (an
  // empty box, a set it builds on that failed) and a part's failing sections
  // are left out of the model and recorded here instead of thrown, so the
  // editor can show every set that does evaluate. Other errors still throw.
  std::vector<ItemError>* item_errors = nullptr;
};

FeModel evaluate_model(const std::vector<MeshedPart>& parts, const ModelDefinition& definition,
                       const EvaluateOptions& options = {});

}  // namespace femesh

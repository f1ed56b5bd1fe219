// Validity check of a block structure, run after every edit.
//
// Errors (the structure cannot be meshed conformingly):
//   - a block refers to an unknown (or removed) vertex id;
//   - a block uses a vertex twice;
//   - a vertex position is not finite;
//   - a face is shared by more than two blocks;
//   - two blocks sharing a face orient it the same way (their outward orders
//     of the face must be reverse of each other);
//   - an edge has no seed, or a seed with divisions <= 0 or a grading that is
//     not a positive finite number;
//   - the edges of one chain carry different divisions or grading.
// Warnings (projection may still give a valid mesh):
//   - an inverted block (a corner Jacobian determinant <= 0) or a badly
//     distorted one (a corner's scaled Jacobian below min_scaled_jacobian);
//   - a chain that cannot be directed consistently while graded.
//
// The corner Jacobian of corner c is det[e1 e2 e3] of the edges to its
// neighbours hex::kCornerFrames[c]; scaled by the product of their lengths.
// Cost: O(B log B) for B blocks.
#pragma once

#include <string>
#include <vector>

#include "femesh/blocks/block_structure.hpp"

namespace femesh {

enum class Severity { warning, error };

struct Diagnostic {
  Severity severity = Severity::error;
  std::string item;     // "block 3", "vertex 7", "edge 2-5", "face 1-2-5-6"
  std::string message;  // "item: message" reads as one sentence
};

struct CheckOptions {
  // A block corner whose scaled Jacobian is below this (but positive) is
  // reported as distorted. Scaled Jacobians lie in [-1, 1]; 1 for a cube.
  double min_scaled_jacobian = 0.2;
};

std::vector<Diagnostic> check_block_structure(const BlockStructure& s,
                                              const CheckOptions& options = {});

// True if no diagnostic is an error.
bool is_valid(const std::vector<Diagnostic>& diagnostics);
Index num_errors(const std::vector<Diagnostic>& diagnostics);

// The 8 corner scaled Jacobians of a block (hex::kCornerFrames order).
std::array<double, 8> corner_scaled_jacobians(const BlockCorners& c);

}  // namespace femesh

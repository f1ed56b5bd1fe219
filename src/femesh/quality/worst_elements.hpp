// The worst elements of a mesh by scaled Jacobian, located, for reports.
//
// worst_elements(mesh, q, count) returns up to `count` hexes ordered worst
// first: elements not proven valid (HexQuality::valid false) before valid
// ones, each group by increasing scaled Jacobian (Verdict's undefined 1e30,
// a degenerate hex, counts as -1), ties by index. Invalid elements come first
// because a hex can fold inside with a fair scaled Jacobian (its corners are
// fine): ranking by scaled Jacobian alone could leave it off the list.
//
// Each has its 0-based index, its element id (index + 1: the element number in
// the .inp femesh writes, the cell number from 1 of a .vtu of hexes only), its
// block when mesh.hex_block is known (femesh's .vtu keeps it as "block_id"),
// and its centroid (the mean of its 8 nodes).
// Input: mesh (nodes, hexes, hex_block empty or #H) and q = its quality.
// Cost: O(#H log count).
#pragma once

#include <optional>
#include <vector>

#include "femesh/core/types.hpp"
#include "femesh/core/hex_mesh.hpp"
#include "femesh/quality/hex_quality.hpp"

namespace femesh {

struct WorstElement {
  Index hex = 0;         // 0-based index into mesh.hexes
  Index element_id = 0;  // hex + 1
  std::optional<Index> block;
  Vec3 centroid = Vec3::Zero();
  double scaled_jacobian = 0;  // as Verdict gives it (1e30: undefined)
  double min_corner_det = 0;
  double min_jacobian_bound = 0;
  bool valid = true;
};

std::vector<WorstElement> worst_elements(const HexMesh& mesh, const HexQuality& q,
                                         size_t count = 20);

}  // namespace femesh

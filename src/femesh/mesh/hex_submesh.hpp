// A region of a hex mesh as a mesh of its own, so that a repair pass costs
// what the region costs, not what the mesh does.
//
// extract_hex_submesh(mesh, region, fixed) copies the hexes `region` (indices
// into mesh.hexes, ascending) and their nodes, renumbered in ascending order
// of the original index (so passes on the submesh are as deterministic as on
// the mesh). A node is held (fixed[local] = 1) if it was fixed, or if a hex
// outside the region uses it: whatever a pass does to the submesh then
// changes no hex outside the region, and every hex around a free node is in
// the submesh, so a pass sees each free node's whole neighbourhood.
// node_on_surface is carried over. write_back copies the free nodes back.
// Cost: O(#region * 8) with two #N marker arrays.
#pragma once

#include <cstdint>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/node_hex_incidence.hpp"

namespace femesh {

struct HexSubmesh {
  HexMesh mesh;
  std::vector<Index> node_of;       // per local node: its index in the whole mesh
  std::vector<std::uint8_t> fixed;  // per local node: 1 if held (above)
  std::vector<Index> hex_of;        // per local hex: its index in the whole mesh
};

// fixed: #N flags or empty.
HexSubmesh extract_hex_submesh(const HexMesh& mesh, const NodeHexIncidence& incidence,
                               const std::vector<Index>& region,
                               const std::vector<std::uint8_t>& fixed);

// Copies the submesh's free nodes' positions into the whole mesh.
void write_back(const HexSubmesh& sub, HexMesh& mesh);

// The hexes within `rings` node rings of the hexes whose scaled Jacobian
// (per hex, `scaled_jacobian`) is below `below` or which are not proven
// valid (`valid[h] == 0`; may be empty), ascending; empty if there are none.
std::vector<Index> region_below(const std::vector<double>& scaled_jacobian,
                                const std::vector<std::uint8_t>& valid, double below, int rings,
                                const std::vector<Hex>& hexes, const NodeHexIncidence& incidence);

}  // namespace femesh

// A hexahedral mesh: the output of meshing and the input of quality and export.
//
// Structure of arrays; every per-node or per-hex array has one entry per node
// or hex, or is empty when unknown (a mesh read from a file has no provenance).
//
// Hex corner order is VTK's VTK_HEXAHEDRON, which is also Abaqus C3D8's:
//
//        7-----------6
//       /|          /|        bottom face 0-1-2-3 counter-clockwise seen
//      4-----------5 |        from the top (+w), top face 4-5-6-7 above it:
//      | |         | |        a positively oriented hex has
//      | 3---------|-2        (x1-x0) x (x3-x0) . (x4-x0) > 0.
//      |/          |/
//      0-----------1
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

struct HexMesh {
  std::vector<Vec3> nodes;  // #N coordinates
  std::vector<Hex> hexes;   // #H, 8 node indices each, VTK / C3D8 order

  // Provenance (may be empty).
  std::vector<Index> hex_block;               // #H: the building block of each hex
  std::vector<std::array<Index, 3>> hex_ijk;  // #H: (i,j,k) of the hex within its block
  std::vector<std::uint8_t> node_on_surface;  // #N: 1 if the node lies on the input surface

  Index num_nodes() const { return static_cast<Index>(nodes.size()); }
  Index num_hexes() const { return static_cast<Index>(hexes.size()); }
};

}  // namespace femesh

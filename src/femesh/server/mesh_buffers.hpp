// Mesh, surface and per-hex quality as binary buffers for the browser.
//
// The editor's page reads these with typed arrays (Float32Array, Uint32Array,
// Int32Array over one ArrayBuffer), so geometry never travels as JSON number
// lists. Every buffer is little-endian, starts with a 32-byte header of eight
// uint32 words, and holds only 4-byte values, so every array starts at a
// multiple of 4 bytes (the alignment typed arrays need):
//
//   header word  0: magic, the 4 ASCII bytes of the kind ("FMSH", "FSRF", "FQLT")
//                1: layout version (1)
//                2: count A    3: count B    4: count C
//                5: header size in bytes (32)
//                6: flags      7: reserved (0)
//
// Mesh "FMSH": A = #N nodes, B = #H hexes, C = #Q boundary quads; flags bit 0
// set for a draft build (optimization skipped). After the header:
//   Float32[3 #N]  node coordinates x0 y0 z0 x1 ...
//   Uint32 [8 #H]  hex corners, VTK_HEXAHEDRON (= C3D8) order
//   Int32  [#H]    block id of each hex (-1 if unknown)
//   Uint32 [4 #Q]  boundary quads (faces of one hex only), counter-clockwise
//                  seen from outside
//   Uint32 [#Q]    the hex each boundary quad belongs to
// Surface "FSRF": A = #P points, B = #T triangles, C = 0:
//   Float32[3 #P] points (scaled as meshed), Uint32[3 #T] triangles.
// Quality "FQLT": A = #H, B = the metric's index in quality_array_names()
// (quality_arrays.hpp), C = 0: Float32[#H], one value per hex (Verdict's
// 1e30 for an undefined value stays 1e30; NaN stays NaN).
//
// Sizes: 32 + 4 (3 #N + 9 #H + 5 #Q) bytes for a mesh, about 5 MB at 10^5 hexes.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "femesh/core/types.hpp"
#include "femesh/core/hex_mesh.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

inline constexpr std::uint32_t kBufferLayoutVersion = 1;
inline constexpr std::size_t kBufferHeaderBytes = 32;
inline constexpr std::uint32_t kMeshBufferDraftFlag = 1;

// The magic word of a kind: its 4 ASCII bytes read as a little-endian uint32.
constexpr std::uint32_t buffer_magic(std::string_view kind) {
  return static_cast<std::uint32_t>(static_cast<unsigned char>(kind[0])) |
         static_cast<std::uint32_t>(static_cast<unsigned char>(kind[1])) << 8 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(kind[2])) << 16 |
         static_cast<std::uint32_t>(static_cast<unsigned char>(kind[3])) << 24;
}

// quads: boundary faces (4 node indices each), quad_hex: the hex of each.
std::string encode_mesh_buffer(const HexMesh& mesh, const std::vector<std::array<Index, 4>>& quads,
                               const std::vector<Index>& quad_hex, bool draft);

std::string encode_surface_buffer(const TriangleSurface& surface);

// values: one per hex (converted to float); metric_index as in the header.
std::string encode_quality_buffer(const std::vector<double>& values, std::uint32_t metric_index);

// The boundary faces of a mesh (faces no other hex shares), outward
// (counter-clockwise seen from outside, model/element_faces.hpp's order of a
// hex's faces), with their hexes, in (hex, face) order: what
// encode_mesh_buffer takes; the same faces as boundary_element_faces.
// O(#H + #N). Throws InputError if a hex refers to a node outside [0, #N).
struct BoundaryQuads {
  std::vector<std::array<Index, 4>> quads;
  std::vector<Index> hex;
};
BoundaryQuads mesh_boundary_quads(const HexMesh& mesh);

}  // namespace femesh

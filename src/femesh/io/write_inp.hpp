// Writing a hex mesh as an Abaqus / CalculiX input file (.inp), atomically.
//
// The file holds the mesh only, for an analysis deck to *INCLUDE or extend:
//   *HEADING                              one line: "femesh hex mesh: <heading>"
//   *NODE, NSET=NALL                      "id,x,y,z", ids 1..#N in node order
//   *ELEMENT, TYPE=C3D8, ELSET=EALL       "id,n1,...,n8", ids 1..#H, VTK = C3D8 order
//   *NSET, NSET=NSURF                     ids of nodes with node_on_surface != 0,
//                                         16 a line; omitted when there are none
// Every data line has at most 16 entries and every entry at most 20 characters
// (CalculiX reads numbers as f20.0); coordinates are written by
// format_inp_number: exactly when the shortest round-trip form fits in 20
// characters, else to 13-17 significant digits.
//
// Input: mesh.nodes (#N, finite), mesh.hexes (#H), optional mesh.node_on_surface
// (#N or empty). Throws InputError naming `path` for a non-finite coordinate,
// a node index out of range, mismatched array sizes or a failed write; no file
// is left behind then (femesh::write_atomically).
// Cost: O(#N + #H), formatted in parallel chunks with oneTBB; about 70 bytes
// per node and per hex.
#pragma once

#include <filesystem>
#include <string>

#include "femesh/core/hex_mesh.hpp"

namespace femesh {

struct InpWriteOptions {
  // Names the source of the mesh in the *HEADING line (e.g. the surface file);
  // line breaks are replaced by spaces. Default: none ("femesh hex mesh").
  std::string heading;
};

void write_inp(const std::filesystem::path& path, const HexMesh& mesh,
               const InpWriteOptions& options = {});

}  // namespace femesh

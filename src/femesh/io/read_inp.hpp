// Reading the hexahedra of an Abaqus / CalculiX input file (.inp).
//
// Reads, with keywords and parameters case-insensitive and blanks ignored:
//   *NODE                 "id, x[, y[, z]]" lines (missing coordinates are 0;
//                         SYSTEM=R only); nodes keep their order in the file,
//                         ids map to 0-based indices;
//   *ELEMENT, TYPE=...    C3D8, C3D8R, C3D8I, C3D8H, ... (any C3D8*): 8 nodes;
//                         C3D20* : the first 8 of 20 nodes; an element may
//                         continue over several lines; any other TYPE is
//                         skipped and counted (records end at a line without
//                         a trailing comma);
//   *NSET, NSET=NSURF     restores node_on_surface (also with GENERATE);
//   "**" comment lines, blank lines, CRLF line ends; keyword lines ending with
//   a comma continue on the next line. Other keywords and their data are ignored;
//   *INCLUDE is refused (its nodes would be missing).
// Elements may come before or after the nodes they use.
//
// Throws InputError(path, "line N: ...") for a malformed number, an element
// with too few or too many nodes, an undefined or twice-defined node id, an
// unsupported keyword option; and for an unreadable file. An empty result (no
// hexahedra) is returned, not thrown: read_hex_mesh decides.
// Cost: O(file size) time and memory.
#pragma once

#include <filesystem>

#include "femesh/io/read_hex_mesh.hpp"

namespace femesh {

HexMeshReadResult read_inp(const std::filesystem::path& path);

}  // namespace femesh

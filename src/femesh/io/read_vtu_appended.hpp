// Reading a .vtu hex mesh with raw appended data without VTK's reader.
//
// read_vtu_appended(path) reads the layout femesh writes (and VTK writes with
// raw appended data, no compression; vtu_appended_layout.hpp): the points
// straight into HexMesh::nodes, the connectivity into HexMesh::hexes, with
// no per-cell objects, and node_on_surface / hex_block / hex_ijk from the
// arrays "on_surface", "block_id" and "block_ijk" as read_vtk_hex_mesh does.
// The result is the same as VTK's reader gives (the same cells taken, the
// same skipped, vtk_hex_cells.hpp).
//
// Returns nullopt, having read nothing into the result, for a file in any
// other layout, or one whose arrays do not lie inside the file or do not hold
// the bytes their counts declare, or whose cell offsets decrease: the caller
// then reads it with VTK, which reads every layout and names what is wrong.
// Throws InputError naming the file for what VTK's path also refuses: a cell
// that refers to a point outside the points, a non-finite coordinate, a read
// error. Memory: what the arrays hold, bounded by the file's size (each
// array is checked against it before anything is allocated).
// Cost: O(file size), one read of each array needed.
#pragma once

#include <filesystem>
#include <optional>

#include "femesh/io/read_hex_mesh.hpp"

namespace femesh {

std::optional<HexMeshReadResult> read_vtu_appended(const std::filesystem::path& path);

}  // namespace femesh

// Reading a hex mesh file: femesh's own output or another mesher's.
//
// read_hex_mesh(path) chooses the reader by the extension (case-insensitive):
//   .vtu  VTK XML unstructured grid: raw appended data (what femesh writes)
//         by read_vtu_appended.hpp, any other layout by
//         vtkXMLUnstructuredGridReader, with the same result; restores
//         mesh.node_on_surface from point data "on_surface", mesh.hex_block from
//         cell data "block_id" and mesh.hex_ijk from "block_ijk" when present;
//   .vtk  legacy VTK unstructured grid (vtkUnstructuredGridReader), e.g.
//         IA-FEMesh's meshes; the same arrays are restored when present;
//   .inp  Abaqus / CalculiX input (read_inp.hpp): *NODE and *ELEMENT blocks;
//         restores node_on_surface from *NSET, NSET=NSURF.
// Hexahedra are VTK_HEXAHEDRON, VTK_VOXEL (renumbered to hex order) and the
// first 8 nodes of quadratic hexahedra (VTK types 25, 29, 33; Abaqus C3D20*);
// every other cell is skipped and counted. Nodes keep their order in the file
// (all of them, also those only skipped cells use).
//
// Throws InputError naming the file when it is missing or unreadable, has an
// unknown extension, holds no hexahedra, or is malformed (the .inp reader names
// the line). VTK's messages are caught, never printed.
// Cost: O(file size).
#pragma once

#include <filesystem>

#include "femesh/core/hex_mesh.hpp"

namespace femesh {

struct HexMeshReadResult {
  HexMesh mesh;
  Index num_skipped_cells = 0;  // cells / elements that are not hexahedra
};

HexMeshReadResult read_hex_mesh_with_report(const std::filesystem::path& path);

// The mesh alone, for callers that need not know about skipped cells.
HexMesh read_hex_mesh(const std::filesystem::path& path);

}  // namespace femesh

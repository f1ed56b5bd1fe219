// Reading the hexahedra of a VTK unstructured grid file (XML .vtu or legacy .vtk).
//
// Used by read_hex_mesh (see there for what is read and restored). Points are
// converted to double; cells other than hexahedra are skipped and counted.
// Throws InputError naming the file when VTK cannot read it (VTK's message is
// kept, not printed) or when it is not an unstructured grid. An empty result
// (no hexahedra) is returned, not thrown: read_hex_mesh decides.
// Cost: O(#points + #cells).
#pragma once

#include <filesystem>

#include "femesh/io/read_hex_mesh.hpp"

namespace femesh {

enum class VtkFileKind { xml, legacy };

HexMeshReadResult read_vtk_hex_mesh(const std::filesystem::path& path, VtkFileKind kind);

}  // namespace femesh

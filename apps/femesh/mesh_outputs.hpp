// Writing a meshed result to the files named by -o, chosen by extension.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "femesh/mesh/hex_mesh.hpp"
#include "femesh/quality/hex_quality.hpp"

namespace femesh::cli {

// .inp and .vtu: the mesh (io/write_inp.hpp, io/write_vtu.hpp); .feb and .msh:
// a one-part model "part" with the whole-part sets of model/add_part.hpp.
inline const std::vector<std::string> kMeshOutputExtensions = {".inp", ".vtu", ".feb", ".msh"};

// Throws InputError unless every path has a known extension and a writable
// directory: checked before meshing so a bad -o fails at once.
void check_mesh_outputs(const std::vector<std::string>& paths);

// Writes each file atomically; `heading` names the source in the .inp heading.
void write_mesh_outputs(const std::vector<std::string>& paths, const HexMesh& mesh,
                        const HexQuality& quality, const std::string& heading);

}  // namespace femesh::cli

// Writing a meshed result to the files named by -o, chosen by extension.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/surface_constraint.hpp"
#include "femesh/model/fe_model.hpp"
#include "femesh/quality/hex_quality.hpp"

namespace femesh::cli {

// Mesh outputs are chosen by extension in io/write_by_extension.hpp.
// The exterior as a surface mesh (io/write_surface_mesh.hpp): S4 or S3 shells
// in .inp, triangles in .stl, quads or triangles in .vtp.
inline const std::vector<std::string> kSkinOutputExtensions = {".inp", ".stl", ".vtp"};

struct MeshOutputOptions {
  std::string heading;  // names the source in the .inp heading
  ElementType element_type = ElementType::C3D8;
  // C3D20 / C3D20R: the surface the boundary mid-edge nodes go onto.
  const SurfaceConstraint* surface = nullptr;
  std::vector<std::string> skins;  // exterior surface files
  bool skin_triangles = false;     // S3 / triangles instead of S4 / quads
};

// Throws InputError unless every path has a known extension and a writable
// directory: checked before meshing so a bad -o fails at once.
void check_mesh_outputs(const std::vector<std::string>& paths,
                        const std::vector<std::string>& skins = {});

// Writes each file atomically.
void write_mesh_outputs(const std::vector<std::string>& paths, const HexMesh& mesh,
                        const HexQuality& quality, const MeshOutputOptions& options);

}  // namespace femesh::cli

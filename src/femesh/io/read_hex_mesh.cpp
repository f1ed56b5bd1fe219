// Choosing the reader of a hex mesh file by its extension; see read_hex_mesh.hpp.
#include "femesh/io/read_hex_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>
#include <string>
#include <system_error>

#include "femesh/core/error.hpp"
#include "femesh/core/input_file.hpp"
#include "femesh/io/read_inp.hpp"
#include "femesh/io/read_vtk_hex_mesh.hpp"

namespace femesh {

HexMeshReadResult read_hex_mesh_with_report(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw InputError(where, "file does not exist");
  if (std::filesystem::is_directory(path, ec))
    throw InputError(where, "is a directory, not a file");
  check_input_file(path);  // a FIFO or device

  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  HexMeshReadResult r;
  if (ext == ".inp") {
    r = read_inp(path);
  } else if (ext == ".vtu") {
    r = read_vtk_hex_mesh(path, VtkFileKind::xml);
  } else if (ext == ".vtk") {
    r = read_vtk_hex_mesh(path, VtkFileKind::legacy);
  } else {
    throw InputError(where, "unknown mesh extension '" + ext + "' (choose from .vtu, .vtk, .inp)");
  }
  if (r.mesh.hexes.empty()) {
    throw InputError(where, "contains no hexahedra (" + std::to_string(r.num_skipped_cells) +
                                " other cells skipped)");
  }
  // Quality measures multiply three edge lengths: a mesh spanning 1e-30
  // underflows (every scaled Jacobian -1 while "invalid 0" was reported).
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 hi = -lo;
  for (const Vec3& p : r.mesh.nodes) {
    if (!p.allFinite()) throw InputError(where, "a node has a non-finite coordinate");
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double span = r.mesh.nodes.empty() ? 1.0 : (hi - lo).norm();
  if (span < 1e-9 || span > 1e12) {
    throw InputError(where, fmt::format("its nodes span {:.3g}", span) +
                                ": outside 1e-9 .. 1e12, where quality measures in double "
                                "precision are meaningful; rescale the mesh");
  }
  return r;
}

HexMesh read_hex_mesh(const std::filesystem::path& path) {
  return read_hex_mesh_with_report(path).mesh;
}

}  // namespace femesh

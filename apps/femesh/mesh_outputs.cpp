#include "mesh_outputs.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <optional>

#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/io/write_by_extension.hpp"
#include "femesh/io/write_surface_mesh.hpp"

namespace femesh::cli {
namespace {

std::string lower_extension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

namespace {

void check_extensions(const std::vector<std::string>& paths,
                      const std::vector<std::string>& valid) {
  for (const std::string& p : paths) {
    const std::string ext = lower_extension(p);
    if (std::find(valid.begin(), valid.end(), ext) == valid.end()) {
      throw InputError(p, fmt::format("unknown output extension '{}' (choose from {})", ext,
                                      fmt::join(valid, ", ")));
    }
    check_writable(p);
  }
}

}  // namespace

void check_mesh_outputs(const std::vector<std::string>& paths,
                        const std::vector<std::string>& skins) {
  for (const std::string& p : paths) {
    output_format_of_path(p);
    check_writable(p);
  }
  check_extensions(skins, kSkinOutputExtensions);
}

void write_mesh_outputs(const std::vector<std::string>& paths, const HexMesh& mesh,
                        const HexQuality& quality, const MeshOutputOptions& options) {
  const MeshWriteOptions write{
      .heading = options.heading, .element_type = options.element_type, .surface = options.surface};
  std::optional<FeModel> model;  // built once for every output that needs it
  for (const std::string& p : paths) write_mesh_by_extension(p, mesh, quality, write, model);
  for (const std::string& p : options.skins) {
    if (!model) model = one_part_model(mesh, write);
    write_surface_mesh(
        p, *model, 0,
        options.skin_triangles ? SurfaceElementShape::triangles : SurfaceElementShape::quads);
  }
}

}  // namespace femesh::cli

#include "mesh_outputs.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <optional>

#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/io/write_feb.hpp"
#include "femesh/io/write_inp.hpp"
#include "femesh/io/write_inp_model.hpp"
#include "femesh/io/write_model_vtu.hpp"
#include "femesh/io/write_msh.hpp"
#include "femesh/io/write_surface_mesh.hpp"
#include "femesh/io/write_vtu.hpp"
#include "femesh/model/add_part.hpp"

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
  check_extensions(paths, kMeshOutputExtensions);
  check_extensions(skins, kSkinOutputExtensions);
}

void write_mesh_outputs(const std::vector<std::string>& paths, const HexMesh& mesh,
                        const HexQuality& quality, const MeshOutputOptions& options) {
  // The one-part model, built once for every output that needs it.
  std::optional<FeModel> model;
  auto one_part_model = [&]() -> const FeModel& {
    if (!model) {
      model.emplace();
      model->heading = options.heading;
      add_part(*model, mesh,
               {.name = "part", .element_type = options.element_type, .surface = options.surface});
    }
    return *model;
  };
  for (const std::string& p : paths) {
    const std::string ext = lower_extension(p);
    if (ext == ".inp" && options.element_type == ElementType::C3D8) {
      write_inp(p, mesh, InpWriteOptions{.heading = options.heading});
    } else if (ext == ".inp") {
      write_inp_model(p, one_part_model());
    } else if (ext == ".vtu" && options.element_type == ElementType::C3D8) {
      write_vtu(p, mesh, &quality);
    } else if (ext == ".vtu") {
      write_model_vtu(p, one_part_model());
    } else if (ext == ".feb") {
      write_feb(p, one_part_model());
    } else if (ext == ".msh") {
      write_msh(p, one_part_model());
    }
  }
  for (const std::string& p : options.skins) {
    write_surface_mesh(
        p, one_part_model(), 0,
        options.skin_triangles ? SurfaceElementShape::triangles : SurfaceElementShape::quads);
  }
}

}  // namespace femesh::cli

#include "mesh_outputs.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>

#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/io/write_feb.hpp"
#include "femesh/io/write_inp.hpp"
#include "femesh/io/write_msh.hpp"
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

void check_mesh_outputs(const std::vector<std::string>& paths) {
  for (const std::string& p : paths) {
    const std::string ext = lower_extension(p);
    if (std::find(kMeshOutputExtensions.begin(), kMeshOutputExtensions.end(), ext) ==
        kMeshOutputExtensions.end()) {
      throw InputError(p, fmt::format("unknown output extension '{}' (choose from {})", ext,
                                      fmt::join(kMeshOutputExtensions, ", ")));
    }
    check_writable(p);
  }
}

void write_mesh_outputs(const std::vector<std::string>& paths, const HexMesh& mesh,
                        const HexQuality& quality, const std::string& heading) {
  for (const std::string& p : paths) {
    const std::string ext = lower_extension(p);
    if (ext == ".inp") {
      write_inp(p, mesh, InpWriteOptions{.heading = heading});
    } else if (ext == ".vtu") {
      write_vtu(p, mesh, &quality);
    } else if (ext == ".feb" || ext == ".msh") {
      FeModel model;
      model.heading = heading;
      add_part(model, mesh, {.name = "part"});
      if (ext == ".feb") {
        write_feb(p, model);
      } else {
        write_msh(p, model);
      }
    }
  }
}

}  // namespace femesh::cli

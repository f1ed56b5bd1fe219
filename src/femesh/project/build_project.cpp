// See build_project.hpp.
#include "femesh/project/build_project.hpp"

#include <fmt/format.h>

#include <cmath>

#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/error.hpp"
#include "femesh/io/iafemesh_blocks.hpp"
#include "femesh/mesh/surface_constraint.hpp"
#include "femesh/project/meshing_option_table.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/read_surface.hpp"

namespace femesh {

namespace fs = std::filesystem;

std::optional<fs::path> project_surface_path(const ProjectFile& p, const fs::path& project_path) {
  if (!p.surface) return std::nullopt;
  const fs::path s(*p.surface);
  if (s.is_absolute()) return s;
  return project_path.parent_path() / s;
}

std::optional<ProjectSurface> load_project_surface(const ProjectFile& p,
                                                   const fs::path& project_path, PhaseLog& log) {
  const std::optional<fs::path> surface_path = project_surface_path(p, project_path);
  if (!surface_path) return std::nullopt;
  if (!fs::exists(*surface_path)) {
    throw InputError(surface_path->string(),
                     "surface file of project " + project_path.string() + " does not exist");
  }
  LoadedSurface loaded =
      log.run("read surface", [&] { return read_surface(*surface_path, {.scale = p.scale}); });
  if (loaded.surface.triangles.empty())
    throw InputError(surface_path->string(), "has no triangles");
  SurfaceDiagnosis diagnosis =
      log.run("diagnose surface", [&] { return diagnose_surface(loaded.surface); });
  ClosestPointIndex index =
      log.run("build closest-point index", [&] { return ClosestPointIndex(loaded.surface); });
  return ProjectSurface{*surface_path, p.scale, std::move(loaded.surface), std::move(diagnosis),
                        std::move(index)};
}

ProjectBuildResult build_project(const ProjectFile& p, const fs::path& project_path,
                                 const ProjectSurface* surface, const MeshingOptions& options,
                                 PhaseLog& log) {
  const BlockStructure& s = p.blocks();
  if (s.num_blocks() == 0) throw InputError(project_path.string(), "the project has no blocks");
  ProjectBuildResult r;
  if (surface == nullptr) {
    static_cast<MeshingResult&>(r) = mesh_block_structure(s, nullptr, options, log);
    return r;
  }
  r.diagnosis = surface->diagnosis;
  const SurfaceConstraint constraint{surface->surface, surface->index};
  static_cast<MeshingResult&>(r) = mesh_block_structure(s, &constraint, options, log);
  std::vector<std::string> defects;
  for (const std::string& defect : r.diagnosis->defects()) {
    defects.push_back("surface defect: " + defect + "; meshing it anyway, check the result");
  }
  r.warnings.insert(r.warnings.begin(), defects.begin(), defects.end());
  return r;
}

ProjectBuildResult build_project(const ProjectFile& p, const fs::path& project_path,
                                 PhaseLog& log) {
  const MeshingOptions options = project_meshing_options(p.meshing, project_path.string());
  if (p.blocks().num_blocks() == 0) {
    throw InputError(project_path.string(), "the project has no blocks");
  }
  const std::optional<ProjectSurface> surface = load_project_surface(p, project_path, log);
  return build_project(p, project_path, surface ? &*surface : nullptr, options, log);
}

std::string path_for_project(const fs::path& file, const fs::path& project_path) {
  std::error_code ec;
  const fs::path abs_file = fs::absolute(file, ec);
  if (ec) return file.string();
  const fs::path dir = fs::absolute(project_path, ec).parent_path();
  if (ec) return abs_file.string();
  const fs::path rel = fs::proximate(abs_file, dir, ec);
  if (ec || rel.empty()) return abs_file.lexically_normal().string();
  return rel.string();
}

ProjectFile new_project_from_surface(const fs::path& surface_path, double scale,
                                     const FitBlockOptions& block, const SeedOptions& seeds) {
  if (!(scale > 0) || !std::isfinite(scale)) throw InputError("--scale", "must be positive");
  const LoadedSurface loaded = read_surface(surface_path, {.scale = scale});
  if (loaded.surface.triangles.empty()) {
    throw InputError(surface_path.string(), "has no triangles");
  }
  const FittedBlock fitted = fit_block(loaded.surface, block);
  const Divisions d = block_divisions(fitted.corners, seeds);
  BlockStructure s;
  Block b;
  for (int c = 0; c < 8; ++c) b.vertices[c] = s.add_vertex({fitted.corners[c], false});
  s.add_block(b);
  for (int e = 0; e < 12; ++e) s.seeds[block_edge(b, e)] = EdgeSeed{d[e / 4], 1.0};
  ProjectFile p;
  p.surface = surface_path.string();
  p.scale = scale;
  p.history = History(std::move(s));
  return p;
}

ProjectFile new_project_from_blocks(const fs::path& blocks_path,
                                    const std::optional<fs::path>& surface_path, double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) throw InputError("--scale", "must be positive");
  if (surface_path && !fs::exists(*surface_path)) {
    throw InputError(surface_path->string(), "no such surface file");
  }
  BlockStructure s = read_iafemesh_blocks(blocks_path);
  fill_chain_seeds(s);
  ProjectFile p;
  if (surface_path) p.surface = surface_path->string();
  p.scale = scale;
  p.history = History(std::move(s));
  return p;
}

}  // namespace femesh

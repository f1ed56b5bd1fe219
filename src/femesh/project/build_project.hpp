// A project file in, its conforming hex mesh and quality out; and new projects.
//
// build_project runs the multiblock job on a project (io/project_json.hpp):
//   with a surface: read it (the project's scale; a relative path is resolved
//   against the project file's directory) -> diagnosis (defects become
//   warnings) -> closest-point index -> mesh_block_structure;
//   without a surface: mesh_block_structure of the blocks as they stand (no
//   projection, no untangling).
//
// Meshing options come from the project's "meshing" object (all optional):
//   "smooth"          int >= 0, at most this many surface smoothing sweeps (default 200)
//   "interior_smooth" int >= 0, at most this many iterations of the interior's
//                     harmonic solve (default 200; 0: transfinite interior)
//   "untangle"        bool, repair folded hexes node by node (default true; surface only)
//   "guarded_smooth"  int >= 0, sweeps of quality-guarded smoothing (default 0)
//   "optimize"        bool, untangle and improve by optimize_hexes (default true;
//                     surface only)
//   "interior"        "elliptic" (default), "harmonic" or "transfinite"
//   "boundary_layer"  bool, pillow the fitted mesh: one layer of hexes along the
//                     surface, then untangle and optimize again (default true;
//                     surface only; mesh_block_structure.hpp)
// Unknown keys are refused, naming them and the valid ones.
//
// Errors (InputError): a missing or unreadable surface (naming the file), bad
// meshing options ("FILE#/meshing/smooth: ..."), a block structure that cannot
// be meshed (naming the edge or block).
//
// The surface stage (read, diagnose, index) can be done once and reused:
// load_project_surface + the build_project overload taking it, as the editor's
// server does to rebuild after every edit (server/editor_session.hpp).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "femesh/blocks/block_divisions.hpp"
#include "femesh/blocks/fit_block.hpp"
#include "femesh/core/phase_log.hpp"
#include "femesh/mesh/mesh_block_structure.hpp"
#include "femesh/project/project_json.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/diagnose_surface.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct ProjectBuildResult : MeshingResult {
  std::optional<SurfaceDiagnosis> diagnosis;  // none without a surface
};

// The project's surface path resolved against the project file's directory
// (as given if absolute); none without a surface.
std::optional<std::filesystem::path> project_surface_path(
    const ProjectFile& p, const std::filesystem::path& project_path);

ProjectBuildResult build_project(const ProjectFile& p, const std::filesystem::path& project_path,
                                 PhaseLog& log);

// A project's surface read (scaled), diagnosed and indexed: what a build needs
// of it. Building the closest-point index is O(#T log #T).
struct ProjectSurface {
  std::filesystem::path path;  // as resolved by project_surface_path
  double scale = 1.0;
  TriangleSurface surface;
  SurfaceDiagnosis diagnosis;
  ClosestPointIndex index;
};

// The project's surface; none if it has none. Errors: a missing file, one
// without triangles, an unreadable one (naming the file).
std::optional<ProjectSurface> load_project_surface(const ProjectFile& p,
                                                   const std::filesystem::path& project_path,
                                                   PhaseLog& log);

// build_project with the surface already loaded (load_project_surface of this
// project, or null when it has none) and the meshing options given (e.g.
// project_meshing_options(p.meshing) with optimize = false for a quick preview).
ProjectBuildResult build_project(const ProjectFile& p, const std::filesystem::path& project_path,
                                 const ProjectSurface* surface, const MeshingOptions& options,
                                 PhaseLog& log);

// `file` as a path relative to the directory of `project_path` (to be stored
// in a project written there), or absolute if no relative path exists.
std::string path_for_project(const std::filesystem::path& file,
                             const std::filesystem::path& project_path);

// A new project of one block around the surface (fit_block), its three chains
// seeded by block_divisions. `surface_path` is read (scaled) to fit the block
// and stored as given in ProjectFile::surface.
ProjectFile new_project_from_surface(const std::filesystem::path& surface_path, double scale,
                                     const FitBlockOptions& block = {},
                                     const SeedOptions& seeds = {});

// A new project of an IA-FEMesh building-block file (io/iafemesh_blocks.hpp),
// its seeds as in the file, with an optional surface (stored as given; its
// existence is checked).
ProjectFile new_project_from_blocks(const std::filesystem::path& blocks_path,
                                    const std::optional<std::filesystem::path>& surface_path,
                                    double scale = 1.0);

}  // namespace femesh

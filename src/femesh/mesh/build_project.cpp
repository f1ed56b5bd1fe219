// See build_project.hpp.
#include "femesh/mesh/build_project.hpp"

#include <fmt/format.h>

#include <cmath>

#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/error.hpp"
#include "femesh/io/iafemesh_blocks.hpp"
#include "femesh/mesh/surface_constraint.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/read_surface.hpp"

namespace femesh {

namespace fs = std::filesystem;

ProjectMeshingOptions project_meshing_options(const nlohmann::json& meshing,
                                              const std::string& where) {
  ProjectMeshingOptions o;
  if (meshing.is_null()) return o;
  if (!meshing.is_object()) throw InputError(where + "#/meshing", "expected an object");
  auto non_negative_int = [&](const std::string& key, const nlohmann::json& v) {
    if (!v.is_number_integer() || v.get<std::int64_t>() < 0 || v.get<std::int64_t>() > 1000000) {
      throw InputError(where + "#/meshing/" + key, "expected an integer in 0..1000000");
    }
    return static_cast<int>(v.get<std::int64_t>());
  };
  for (const auto& [key, v] : meshing.items()) {
    if (key == "smooth") {
      o.mesh.smooth.iterations = non_negative_int(key, v);
    } else if (key == "interior_smooth") {
      o.mesh.interior_smooth_iterations = non_negative_int(key, v);
    } else if (key == "untangle") {
      if (!v.is_boolean()) throw InputError(where + "#/meshing/untangle", "expected true or false");
      if (!v.get<bool>()) o.untangle.max_sweeps = 0;
    } else {
      throw InputError(where + "#/meshing/" + key,
                       "unknown meshing option; valid: smooth, interior_smooth, untangle");
    }
  }
  return o;
}

std::optional<fs::path> project_surface_path(const ProjectFile& p, const fs::path& project_path) {
  if (!p.surface) return std::nullopt;
  const fs::path s(*p.surface);
  if (s.is_absolute()) return s;
  return project_path.parent_path() / s;
}

ProjectBuildResult build_project(const ProjectFile& p, const fs::path& project_path,
                                 PhaseLog& log) {
  const ProjectMeshingOptions options = project_meshing_options(p.meshing, project_path.string());
  const BlockStructure& s = p.blocks();
  if (s.num_blocks() == 0) throw InputError(project_path.string(), "the project has no blocks");
  ProjectBuildResult r;
  const std::optional<fs::path> surface_path = project_surface_path(p, project_path);
  if (!surface_path) {
    r.mesh = generate_multiblock_mesh(s, nullptr, options.mesh, log);
  } else {
    if (!fs::exists(*surface_path)) {
      throw InputError(surface_path->string(),
                       "surface file of project " + project_path.string() + " does not exist");
    }
    const LoadedSurface loaded =
        log.run("read surface", [&] { return read_surface(*surface_path, {.scale = p.scale}); });
    if (loaded.surface.triangles.empty()) {
      throw InputError(surface_path->string(), "has no triangles");
    }
    r.diagnosis = log.run("diagnose surface", [&] { return diagnose_surface(loaded.surface); });
    for (const std::string& defect : r.diagnosis->defects()) {
      r.warnings.push_back("surface defect: " + defect + "; meshing it anyway, check the result");
    }
    const ClosestPointIndex index =
        log.run("build closest-point index", [&] { return ClosestPointIndex(loaded.surface); });
    const SurfaceConstraint constraint{loaded.surface, index};
    r.mesh = generate_multiblock_mesh(s, &constraint, options.mesh, log);
    r.untangle = log.run(
        "untangle", [&] { return untangle_hexes(r.mesh.mesh, &constraint, options.untangle); });
    if (r.untangle.skipped) {
      r.warnings.push_back(fmt::format(
          "untangling skipped: {} of {} hexes are inverted, too many for local repair; the "
          "blocks do not fit this shape (move or split them)",
          r.untangle.num_inverted_before, r.mesh.mesh.num_hexes()));
    }
  }
  const HexMesh& m = r.mesh.mesh;
  r.quality = log.run("quality", [&] { return compute_hex_quality(m.nodes, m.hexes); });
  r.summary = summarize_quality(r.quality);
  if (r.summary.num_nonpositive_jacobian > 0) {
    r.warnings.push_back(fmt::format(
        "{} of {} elements are invalid (Jacobian <= 0 at a corner); move, split or reseed the "
        "blocks, or raise the meshing smooth iterations",
        r.summary.num_nonpositive_jacobian, r.summary.num_hexes));
  }
  return r;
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

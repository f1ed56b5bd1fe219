#include "femesh/mesh/mesh_surface.hpp"

#include <fmt/format.h>

#include "femesh/core/error.hpp"

namespace femesh {

MeshSurfaceResult mesh_surface(const TriangleSurface& surface, const MeshSurfaceOptions& options,
                               PhaseLog& log) {
  if (surface.triangles.empty()) throw InputError("surface", "has no triangles");
  MeshSurfaceResult r;
  r.diagnosis = log.run("diagnose surface", [&] { return diagnose_surface(surface); });
  for (const std::string& defect : r.diagnosis.defects()) {
    r.warnings.push_back("surface defect: " + defect + "; meshing it anyway, check the result");
  }
  r.block = fit_block(surface, options.block);
  r.divisions = block_divisions(r.block.corners, options.seeds);
  const ClosestPointIndex index =
      log.run("build closest-point index", [&] { return ClosestPointIndex(surface); });
  const SurfaceConstraint constraint{surface, index};
  r.mesh = generate_block_mesh(r.block.corners, r.divisions, &constraint, options.mesh, log);
  r.untangle =
      log.run("untangle", [&] { return untangle_hexes(r.mesh, &constraint, options.untangle); });
  r.quality = log.run("quality", [&] { return compute_hex_quality(r.mesh.nodes, r.mesh.hexes); });
  r.summary = summarize_quality(r.quality);
  if (r.untangle.skipped) {
    r.warnings.push_back(fmt::format(
        "untangling skipped: {} of {} hexes are inverted, too many for local repair; the "
        "block does not fit this shape (try --oriented or more blocks)",
        r.untangle.num_inverted_before, r.mesh.num_hexes()));
  }
  if (r.summary.num_nonpositive_jacobian > 0) {
    r.warnings.push_back(
        fmt::format("{} of {} elements are invalid (Jacobian <= 0 at a corner); try more --smooth "
                    "iterations, --oriented or other divisions",
                    r.summary.num_nonpositive_jacobian, r.summary.num_hexes));
  }
  return r;
}

}  // namespace femesh

#include "femesh/mesh/grid_meshing.hpp"

#include <fmt/format.h>

namespace femesh {

MeshingResult mesh_grid_result(const TriangleSurface& surface, const SurfaceConstraint& constraint,
                               const MeshingOptions& options, const GridMeshOptions& grid,
                               GridMeshReport& report, PhaseLog& log) {
  GridMeshOptions g = grid;
  g.post = post_mesh_options(options);
  g.post.improve_before_layer = false;
  g.post.surface_smooth = options.mesh.smooth;
  g.post.interior = options.mesh.interior;
  if (options.mesh.interior_method == InteriorMethod::transfinite)
    g.post.interior.max_iterations = 0;
  GridMesh m = mesh_surface_grid(surface, constraint, g, log);
  MeshingResult out;
  out.mesh = std::move(m.mesh);
  out.surface_smoothing = m.post.surface_smoothing;
  out.interior_smoothing = m.post.interior;
  out.untangle = m.post.untangle;
  out.guarded = m.post.guarded;
  out.optimize = std::move(m.post.optimize);
  out.layer = std::move(m.post.layer);
  out.warnings = std::move(m.post.warnings);
  out.quality =
      log.run("quality", [&] { return compute_hex_quality(out.mesh.nodes, out.mesh.hexes); });
  out.summary = summarize_quality(out.quality);
  if (out.summary.num_invalid > 0) {
    out.warnings.push_back(fmt::format(
        "{} of {} elements are invalid (det J is not positive everywhere in them); try another "
        "element size (--element-size)",
        out.summary.num_invalid, out.summary.num_hexes));
  }
  report = std::move(m.grid);
  return out;
}

}  // namespace femesh

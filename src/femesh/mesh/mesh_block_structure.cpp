#include "femesh/mesh/mesh_block_structure.hpp"

#include <fmt/format.h>

namespace femesh {

MeshingResult mesh_block_structure(const BlockStructure& structure,
                                   const SurfaceConstraint* surface, const MeshingOptions& options,
                                   PhaseLog& log) {
  MeshingResult r;
  static_cast<MultiblockMesh&>(r) = generate_multiblock_mesh(structure, surface, options.mesh, log);
  if (surface != nullptr) {
    r.untangle =
        log.run("untangle", [&] { return untangle_hexes(r.mesh, surface, options.untangle); });
    if (r.untangle.skipped) {
      r.warnings.push_back(fmt::format(
          "untangling skipped: {} of {} hexes are inverted, too many for local repair; the "
          "blocks do not fit this shape (try --oriented, or move or split the blocks)",
          r.untangle.num_inverted_before, r.mesh.num_hexes()));
    }
  }
  if (surface != nullptr && options.guarded.sweeps > 0) {
    r.guarded = log.run("guarded smoothing", [&] {
      return guarded_smooth(r.mesh, surface, r.feature_node, options.guarded);
    });
  }
  r.quality = log.run("quality", [&] { return compute_hex_quality(r.mesh.nodes, r.mesh.hexes); });
  r.summary = summarize_quality(r.quality);
  if (r.summary.num_nonpositive_jacobian > 0) {
    r.warnings.push_back(fmt::format(
        "{} of {} elements are invalid (Jacobian <= 0 at a corner); move, split or reseed the "
        "blocks (femesh project), or try --oriented",
        r.summary.num_nonpositive_jacobian, r.summary.num_hexes));
  }
  return r;
}

}  // namespace femesh

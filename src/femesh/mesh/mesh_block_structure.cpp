#include "femesh/mesh/mesh_block_structure.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace femesh {
namespace {

void optimize(MeshingResult& r, const SurfaceConstraint* surface, const MeshingOptions& options,
              PhaseLog& log) {
  OptimizeSummary& o = r.optimize;
  o.ran = true;
  // Feature edges and structure vertices stay (they carry the block
  // structure's shape on the bone); the other surface nodes slide.
  o.features_fixed = log.run("optimize", [&] {
    return optimize_hexes(r.mesh, surface, r.feature_node, options.optimizer);
  });
  if (o.features_fixed.invalid_after == 0 || !options.release_features) return;
  // What is still invalid is untangled with fewer nodes held, and without the
  // improvement phase, so the released nodes move only near invalid hexes:
  // first the feature edges slide, then (an O-grid has no feature edges, but
  // its vertices sit where the box's corners projected) the vertices too.
  OptimizeOptions untangle_only = options.optimizer;
  untangle_only.improve_passes = 0;
  const bool has_feature_edges = std::find(r.feature_node.begin(), r.feature_node.end(),
                                           kFeatureEdgeNode) != r.feature_node.end();
  if (has_feature_edges) {
    std::vector<std::uint8_t> vertices(r.feature_node.size(), 0);
    for (size_t n = 0; n < vertices.size(); ++n) {
      vertices[n] = r.feature_node[n] == kStructureVertexNode ? 1 : 0;
    }
    o.features_released = log.run("optimize, feature edges sliding", [&] {
      return optimize_hexes(r.mesh, surface, vertices, untangle_only);
    });
    if (o.features_released->invalid_after == 0) return;
  }
  o.vertices_released = log.run("optimize, vertices sliding",
                                [&] { return optimize_hexes(r.mesh, surface, {}, untangle_only); });
}

}  // namespace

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
  if (surface != nullptr && options.optimize) {
    optimize(r, surface, options, log);
  }
  if (surface != nullptr && options.restore_validity) {
    r.restore = log.run("restore validity", [&] {
      return restore_validity(r.mesh, *surface, options.optimizer, options.restore);
    });
    if (r.restore.nodes_off_surface > 0) {
      r.warnings.push_back(fmt::format(
          "{} boundary nodes left the surface, by at most {:.3g}, so that every element is "
          "valid (where no placement on the surface is)",
          r.restore.nodes_off_surface, r.restore.max_off_surface));
    }
  }
  r.quality = log.run("quality", [&] { return compute_hex_quality(r.mesh.nodes, r.mesh.hexes); });
  r.summary = summarize_quality(r.quality);
  if (r.summary.num_invalid > 0) {
    r.warnings.push_back(fmt::format(
        "{} of {} elements are invalid (det J is not positive everywhere in them); try another "
        "block fit (--oriented, --ogrid) or size, or move, split or reseed the blocks (femesh "
        "project)",
        r.summary.num_invalid, r.summary.num_hexes));
  }
  return r;
}

}  // namespace femesh

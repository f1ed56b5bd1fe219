#include "femesh/mesh/mesh_block_structure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>

#include "femesh/mesh/node_adjacency.hpp"

namespace femesh {
namespace {

// The boundary layer, with the provenance that meshing keeps up to date: the
// exterior block faces' hexes become the layer's hexes on them (their nodes,
// the surface nodes, keep their indices) and the copies are no feature nodes.
void insert_layer(MeshingResult& r, const MeshingOptions& options) {
  const BoundaryLayer layer = insert_boundary_layer(r.mesh, options.layer);
  r.layer.inserted = true;
  r.layer.nodes = static_cast<Index>(layer.outer_nodes.size());
  r.layer.hexes = static_cast<Index>(layer.base_hex.size());
  if (!r.feature_node.empty()) r.feature_node.resize(r.mesh.nodes.size(), 0);
  if (std::getenv("FEMESH_LAYER_FREE")) std::fill(r.feature_node.begin(), r.feature_node.end(), 0);
  // The layer's hexes on each old hex, in compressed rows.
  std::vector<Index> start(layer.first_hex + 1, 0);
  for (Index b : layer.base_hex) ++start[b + 1];
  for (size_t h = 1; h < start.size(); ++h) start[h] += start[h - 1];
  std::vector<Index> on(layer.base_hex.size()), fill(start.begin(), start.end() - 1);
  for (size_t q = 0; q < layer.base_hex.size(); ++q)
    on[fill[layer.base_hex[q]]++] = layer.first_hex + static_cast<Index>(q);
  for (ExteriorBlockFace& ef : r.exterior_faces) {
    std::vector<Index> hexes;
    for (Index h : ef.hexes) {
      for (Index i = start[h]; i < start[h + 1]; ++i) {
        const Hex& x = r.mesh.hexes[on[i]];
        bool inside = true;
        for (int c = 4; c < 8 && inside; ++c)
          inside = std::binary_search(ef.nodes.begin(), ef.nodes.end(), x[c]);
        if (inside) hexes.push_back(on[i]);
      }
    }
    ef.hexes = std::move(hexes);
  }
  if (std::getenv("FEMESH_LAYER_NO_HARMONIC") == nullptr &&
      options.mesh.interior_method != InteriorMethod::transfinite &&
      options.mesh.interior.max_iterations > 0) {
    std::vector<Index> inner;
    for (Index n = 0; n < r.mesh.num_nodes(); ++n)
      if (!r.mesh.node_on_surface[n]) inner.push_back(n);
    r.layer.interior = harmonic_nodes(hex_edge_adjacency(r.mesh.num_nodes(), r.mesh.hexes), inner,
                                      options.mesh.interior, r.mesh.nodes);
  }
}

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
                                   const SurfaceConstraint* surface, const MeshingOptions& in,
                                   PhaseLog& log) {
  MeshingOptions options = in;
  if (const char* e = std::getenv("FEMESH_LAYER")) options.boundary_layer = e[0] == '1';
  if (const char* e = std::getenv("FEMESH_LAYER_T")) options.layer.thickness = std::atof(e);
  MeshingResult r;
  static_cast<MultiblockMesh&>(r) = generate_multiblock_mesh(structure, surface, options.mesh, log);
  if (surface != nullptr && options.boundary_layer) {
    log.run("boundary layer", [&] { insert_layer(r, options); });
  }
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

#include "femesh/mesh/post_mesh_stages.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "femesh/core/error.hpp"
#include "femesh/mesh/layer_thickness.hpp"
#include "femesh/mesh/node_adjacency.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"
#include "femesh/quality/variant_score.hpp"
#include "femesh/surface/signed_volume.hpp"

namespace femesh {
namespace {

// The held flags the optimizer and guarded smoothing take: 1 on a curve, 2 fixed.
constexpr std::uint8_t kHeldOnCurve = 1;
constexpr std::uint8_t kHeldFixed = 2;

std::vector<std::uint8_t> held_flags(const std::vector<NodeRole>& roles) {
  std::vector<std::uint8_t> held(roles.size(), 0);
  for (size_t n = 0; n < roles.size(); ++n) {
    held[n] = roles[n] == NodeRole::on_curve                                     ? kHeldOnCurve
              : roles[n] == NodeRole::fixed || roles[n] == NodeRole::off_surface ? kHeldFixed
                                                                                 : 0;
  }
  return held;
}

// held: the nodes that stay unless hexes are left invalid with them held.
void optimize(HexMesh& mesh, const SurfaceConstraint& surface, const OptimizeOptions& optimizer,
              bool release_features, const std::vector<std::uint8_t>& held, OptimizeSummary& o,
              PhaseLog& log) {
  o.ran = true;
  // Feature edges and structure vertices stay (they carry the block
  // structure's shape on the bone); the other surface nodes slide.
  o.features_fixed =
      log.run("optimize", [&] { return optimize_hexes(mesh, &surface, held, optimizer); });
  if (o.features_fixed.invalid_after == 0 || !release_features) return;
  // What is still invalid is untangled with fewer nodes held, and without the
  // improvement phase, so the released nodes move only near invalid hexes:
  // first the feature edges slide, then (an O-grid has no feature edges, but
  // its vertices sit where the box's corners projected) the vertices too.
  OptimizeOptions untangle_only = optimizer;
  untangle_only.improve_passes = 0;
  const bool has_feature_edges = std::find(held.begin(), held.end(), kHeldOnCurve) != held.end();
  if (has_feature_edges) {
    std::vector<std::uint8_t> vertices(held.size(), 0);
    for (size_t n = 0; n < vertices.size(); ++n) vertices[n] = held[n] == kHeldFixed ? 1 : 0;
    o.features_released = log.run("optimize, feature edges sliding", [&] {
      return optimize_hexes(mesh, &surface, vertices, untangle_only);
    });
    if (o.features_released->invalid_after == 0) return;
  }
  o.vertices_released = log.run("optimize, vertices sliding",
                                [&] { return optimize_hexes(mesh, &surface, {}, untangle_only); });
}

// The layered mesh, every surface node sliding.
void after_layer(HexMesh& mesh, const SurfaceConstraint& surface, const PostMeshOptions& options,
                 BoundaryLayerReport& layer, PhaseLog& log) {
  layer.untangle = log.run("untangle, boundary layer",
                           [&] { return untangle_hexes(mesh, &surface, options.untangle); });
  if (!options.optimize) return;
  const std::vector<std::uint8_t> none(mesh.nodes.size(), 0);
  optimize(mesh, surface, options.layer_optimizer, options.release_features, none, layer.optimize,
           log);
  // The optimizer stops at its work limit with hexes it never reached below
  // 0.3; guarded Laplacian moves reach every node, cheaply, and never lower a
  // local minimum (nor, so, the mesh's).
  if (options.layer_guarded.sweeps > 0) {
    layer.guarded = log.run("guarded smoothing, boundary layer", [&] {
      return guarded_smooth(mesh, &surface, none, options.layer_guarded);
    });
  }
  // Smoothing moves nodes the optimizer could not reach: what is still
  // invalid gets one more optimization from there, kept only if the
  // acceptance rule finds it better (the phalanx O-grid: 3 -> 0).
  if (count_invalid_hexes(mesh) > 0) {
    const double target = std::abs(signed_volume(surface.surface));
    const std::vector<Vec3> kept = mesh.nodes;
    layer.retry_before = score_hexes(mesh.nodes, mesh.hexes, target);
    OptimizeSummary retry;
    optimize(mesh, surface, options.layer_optimizer, options.release_features, none, retry, log);
    layer.retry_after = score_hexes(mesh.nodes, mesh.hexes, target);
    layer.retry_kept = better_variant(layer.retry_after, layer.retry_before);
    if (!layer.retry_kept) mesh.nodes = kept;
    layer.retry = std::move(retry);
  }
  if (options.interior_improvement) {
    // No surface: optimize_hexes holds every node_on_surface node.
    layer.interior = log.run("optimize, surface fixed", [&] {
      return optimize_hexes(mesh, nullptr, none, options.interior_optimizer);
    });
  }
  if (options.surface_search.sweeps > 0) {
    // The worst hexes' nodes search, the surface nodes sliding where the
    // hexes around them are all valid: the layer hexes on a poor surface
    // quad can only gain by moving its nodes (the open phalanx 0.076 ->
    // 0.154, the IA-FEMesh bone 0.098 -> 0.140).
    layer.surface_search = log.run("search, surface nodes", [&] {
      return guarded_smooth(mesh, &surface, none, options.surface_search);
    });
  }
  if (options.interior_search.sweeps > 0) {
    // No surface: guarded_smooth holds every node_on_surface node.
    layer.search = log.run("search, surface fixed", [&] {
      return guarded_smooth(mesh, nullptr, none, options.interior_search);
    });
  }
}

// The stages before the boundary layer, the held nodes held.
void improve_before_layer(HexMesh& mesh, const SurfaceConstraint& surface,
                          const std::vector<std::uint8_t>& held, const PostMeshOptions& options,
                          PostMeshReport& r, PhaseLog& log) {
  r.untangle =
      log.run("untangle", [&] { return untangle_hexes(mesh, &surface, options.untangle); });
  if (r.untangle.skipped) {
    r.warnings.push_back(fmt::format(
        "untangling skipped: {} of {} hexes are inverted, too many for local repair; the "
        "blocks do not fit this shape (try --oriented, or move or split the blocks)",
        r.untangle.num_inverted_before, mesh.num_hexes()));
  }
  if (options.guarded.sweeps > 0) {
    r.guarded = log.run("guarded smoothing",
                        [&] { return guarded_smooth(mesh, &surface, held, options.guarded); });
  }
  if (options.optimize) {
    // The layer that follows gives every hex at most one face on the
    // surface, and the run after it moves their nodes freely: improving the
    // hexes with more before it is work the layer undoes (the phalanx: 1.0 M
    // hex evaluations over 3 668 hexes for a minimum of 0.022, against 0.25 M
    // over 680 for the same).
    OptimizeOptions optimizer = options.optimizer;
    if (options.boundary_layer) optimizer.improve_max_surface_faces = 1;
    optimize(mesh, surface, optimizer, options.release_features, held, r.optimize, log);
  }
}

}  // namespace

Index count_invalid_hexes(const HexMesh& mesh) {
  return tbb::parallel_reduce(
      tbb::blocked_range<size_t>(0, mesh.hexes.size(), 4096), Index{0},
      [&](const tbb::blocked_range<size_t>& r, Index n) {
        for (size_t h = r.begin(); h != r.end(); ++h) {
          HexCorners x;
          for (int c = 0; c < 8; ++c) x[c] = mesh.nodes[mesh.hexes[h][c]];
          n += min_jacobian_bound(x) <= 0;
        }
        return n;
      },
      std::plus<>());
}

PostMeshReport run_post_mesh_stages(HexMesh& mesh, const SurfaceConstraint& surface,
                                    const std::vector<NodeRole>& roles,
                                    const std::vector<std::array<Index, 4>>& boundary_quads,
                                    const PostMeshOptions& options, PhaseLog& log) {
  if (roles.size() != mesh.nodes.size()) {
    throw InputError("post-mesh stages",
                     fmt::format("{} node roles for {} nodes", roles.size(), mesh.nodes.size()));
  }
  PostMeshReport r;
  mesh.node_on_surface.assign(mesh.nodes.size(), 0);
  for (size_t n = 0; n < roles.size(); ++n)
    mesh.node_on_surface[n] = roles[n] != NodeRole::free && roles[n] != NodeRole::off_surface;
  const std::vector<std::uint8_t> held = held_flags(roles);
  if (options.surface_smooth.iterations > 0 && !boundary_quads.empty()) {
    r.surface_smoothing = log.run("smooth", [&] {
      std::vector<Index> sliding;
      for (Index n = 0; n < mesh.num_nodes(); ++n)
        if (roles[n] == NodeRole::on_surface) sliding.push_back(n);
      const NodeAdjacency adjacency = quad_edge_adjacency(mesh.num_nodes(), boundary_quads);
      return smooth_surface_nodes(surface, adjacency, sliding, options.surface_smooth, mesh.nodes);
    });
  }
  if (options.interior.max_iterations > 0) {
    r.interior = log.run("smooth interior", [&] {
      std::vector<Index> inner;
      for (Index n = 0; n < mesh.num_nodes(); ++n)
        if (roles[n] == NodeRole::free) inner.push_back(n);
      return harmonic_nodes(hex_edge_adjacency(mesh.num_nodes(), mesh.hexes), inner,
                            options.interior, mesh.nodes);
    });
  }
  if (options.improve_before_layer) improve_before_layer(mesh, surface, held, options, r, log);
  if (options.boundary_layer) {
    // The mesh is as good as its topology allows: pillow it, then repair and
    // improve again with every surface node sliding (the layer's hexes have
    // one face on the surface, so the held nodes need not stay where they
    // were for its shape).
    r.inserted =
        log.run("boundary layer", [&] { return insert_boundary_layer(mesh, options.layer); });
    r.layer.inserted = true;
    r.layer.nodes = static_cast<Index>(r.inserted->outer_nodes.size());
    r.layer.hexes = static_cast<Index>(r.inserted->base_hex.size());
    // The layer's thickness is part of its definition: every stage below
    // keeps each copy at least the layer's minimum from its surface node
    // (layer_thickness.hpp, edge_length_bounds.hpp).
    PostMeshOptions bounded = options;
    // Off by default (LayerThicknessOptions::at_insertion): where the block
    // mesh's outer hexes are thinner than the layer's target, the copies go
    // out to it and the nodes behind them follow.
    if (options.layer_thickness.at_insertion) {
      LayerThicknessOptions at_insertion = options.layer_thickness;
      at_insertion.keep_local_worst = true;
      log.run("boundary layer thickness, at insertion",
              [&] { return restore_layer_thickness(mesh, *r.inserted, at_insertion); });
    }
    const EdgeLengthBounds layer_bounds =
        options.layer_thickness.during_stages
            ? layer_edge_bounds(mesh, *r.inserted, options.layer_thickness)
            : EdgeLengthBounds{};
    if (!layer_bounds.empty()) {
      for (OptimizeOptions* o : {&bounded.layer_optimizer, &bounded.interior_optimizer})
        o->edge_bounds = &layer_bounds;
      for (GuardedSmoothOptions* g :
           {&bounded.layer_guarded, &bounded.interior_search, &bounded.surface_search})
        g->edge_bounds = &layer_bounds;
    }
    after_layer(mesh, surface, bounded, r.layer, log);
    // The stages above move the layer's copies toward the surface where that
    // raises a poor hex (the searches most); the layer's thickness is put
    // back wherever that keeps the mesh valid and its minimum scaled Jacobian
    // (layer_thickness.hpp).
    log.run("boundary layer thickness",
            [&] { return restore_layer_thickness(mesh, *r.inserted, options.layer_thickness); });
  }
  return r;
}

}  // namespace femesh

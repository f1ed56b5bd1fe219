#include "femesh/mesh/mesh_block_structure.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <functional>

#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/error.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"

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
}

// held: the feature nodes (feature_node's flags) that stay unless hexes are
// left invalid with them held.
void optimize(MeshingResult& r, const SurfaceConstraint* surface, const MeshingOptions& options,
              const std::vector<std::uint8_t>& held, OptimizeSummary& o, PhaseLog& log) {
  o.ran = true;
  // Feature edges and structure vertices stay (they carry the block
  // structure's shape on the bone); the other surface nodes slide.
  o.features_fixed =
      log.run("optimize", [&] { return optimize_hexes(r.mesh, surface, held, options.optimizer); });
  if (o.features_fixed.invalid_after == 0 || !options.release_features) return;
  // What is still invalid is untangled with fewer nodes held, and without the
  // improvement phase, so the released nodes move only near invalid hexes:
  // first the feature edges slide, then (an O-grid has no feature edges, but
  // its vertices sit where the box's corners projected) the vertices too.
  OptimizeOptions untangle_only = options.optimizer;
  untangle_only.improve_passes = 0;
  const bool has_feature_edges =
      std::find(held.begin(), held.end(), kFeatureEdgeNode) != held.end();
  if (has_feature_edges) {
    std::vector<std::uint8_t> vertices(held.size(), 0);
    for (size_t n = 0; n < vertices.size(); ++n) {
      vertices[n] = held[n] == kStructureVertexNode ? 1 : 0;
    }
    o.features_released = log.run("optimize, feature edges sliding", [&] {
      return optimize_hexes(r.mesh, surface, vertices, untangle_only);
    });
    if (o.features_released->invalid_after == 0) return;
  }
  o.vertices_released = log.run("optimize, vertices sliding",
                                [&] { return optimize_hexes(r.mesh, surface, {}, untangle_only); });
}

// Hexes not proven valid (a Bernstein coefficient of det J <= 0), in parallel.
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

// One pass of the pipeline up to (not including) restoring validity and the
// quality report.
MeshingResult mesh_attempt(const BlockStructure& structure, const SurfaceConstraint* surface,
                           const MeshingOptions& options, PhaseLog& log) {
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
    optimize(r, surface, options, r.feature_node, r.optimize, log);
  }
  if (surface != nullptr && options.boundary_layer) {
    // The mesh is as good as its topology allows: pillow it, then repair and
    // improve again with every surface node sliding (the layer's hexes have
    // one face on the surface, so the block's edges need not stay where they
    // were for its shape).
    log.run("boundary layer", [&] { insert_layer(r, options); });
    r.layer.untangle = log.run("untangle, boundary layer",
                               [&] { return untangle_hexes(r.mesh, surface, options.untangle); });
    if (options.optimize) {
      const std::vector<std::uint8_t> none(r.mesh.nodes.size(), 0);
      MeshingOptions after = options;
      after.optimizer = options.layer_optimizer;
      optimize(r, surface, after, none, r.layer.optimize, log);
      // The optimizer stops at its work limit with hexes it never reached
      // below 0.3; guarded Laplacian moves reach every node, cheaply, and
      // never lower a local minimum (nor, so, the mesh's).
      if (options.layer_guarded.sweeps > 0) {
        r.layer.guarded = log.run("guarded smoothing, boundary layer", [&] {
          return guarded_smooth(r.mesh, surface, none, options.layer_guarded);
        });
      }
      // Smoothing moves nodes the optimizer could not reach: what is still
      // invalid gets one more optimization from there, kept only if it
      // leaves fewer invalid hexes (the phalanx O-grid: 3 -> 0).
      const Index invalid = count_invalid_hexes(r.mesh);
      if (invalid > 0) {
        const std::vector<Vec3> kept = r.mesh.nodes;
        OptimizeSummary retry;
        optimize(r, surface, after, none, retry, log);
        r.layer.retry_kept = retry.invalid_after() < invalid;
        if (!r.layer.retry_kept) r.mesh.nodes = kept;
        r.layer.retry = std::move(retry);
      }
      if (options.interior_improvement) {
        // No surface: optimize_hexes holds every node_on_surface node.
        r.layer.interior = log.run("optimize, surface fixed", [&] {
          return optimize_hexes(r.mesh, nullptr, none, options.interior_optimizer);
        });
      }
      if (options.surface_search.sweeps > 0) {
        // The worst hexes' nodes search, the surface nodes sliding where the
        // hexes around them are all valid: the layer hexes on a poor surface
        // quad can only gain by moving its nodes (the open phalanx 0.076 ->
        // 0.154, the IA-FEMesh bone 0.098 -> 0.140).
        r.layer.surface_search = log.run("search, surface nodes", [&] {
          return guarded_smooth(r.mesh, surface, none, options.surface_search);
        });
      }
      if (options.interior_search.sweeps > 0) {
        // No surface: guarded_smooth holds every node_on_surface node.
        r.layer.search = log.run("search, surface fixed", [&] {
          return guarded_smooth(r.mesh, nullptr, none, options.interior_search);
        });
      }
    }
  }
  return r;
}

}  // namespace

MeshingResult mesh_block_structure(const BlockStructure& structure,
                                   const SurfaceConstraint* surface, const MeshingOptions& options,
                                   PhaseLog& log) {
  // Before any memory is spent: the blocks' hexes and, with a surface, the
  // layer's one per boundary quad (an O-grid or a layer adds what the
  // seeds' I*J*K did not count).
  const std::int64_t blocks = num_hexes(structure);
  const std::int64_t layer =
      surface != nullptr && options.boundary_layer ? num_boundary_quads(structure) : 0;
  if (blocks + layer > options.max_hexes) {
    throw InputError(
        "seeds", fmt::format("the mesh would have {} hexes ({} in the blocks, {} in the "
                             "boundary layer), over the limit of {} (about {:.1f} GB of "
                             "memory); coarsen the seeds (femesh mesh and project new also "
                             "take --max-elements)",
                             blocks + layer, blocks, layer, options.max_hexes,
                             static_cast<double>(blocks + layer) * 250e-9));
  }
  MeshingResult r = mesh_attempt(structure, surface, options, log);
  // Hexes left invalid stand, as a rule, on surface quads that projection
  // and smoothing left almost flat-angled (where three blocks' faces meet, or
  // over a hole's rim); the whole pipeline again from a surface whose quads'
  // worst angles are opened (improve_surface_quads.hpp) is kept if it leaves
  // no invalid hex. Only then: by default it is not the better choice (the
  // one-block femur and the IA-FEMesh bone leave 34 and 6 invalid with it,
  // against none), but where the first pass has failed it can mend it (the
  // open low-resolution phalanx, 6 -> 0).
  const bool can_fall_back =
      surface != nullptr && options.optimize && options.fallback_surface_quads.sweeps > 0 &&
      options.mesh.surface_quads.sweeps == 0 && options.mesh.smooth.iterations > 0;
  // Then the other interior where the result is still invalid or poor
  // (MeshingOptions::fallback_interior): the better of the two stands.
  const bool can_try_interior = surface != nullptr && options.optimize &&
                                options.fallback_interior &&
                                options.mesh.interior_method != InteriorMethod::transfinite;
  // The result's invalid hexes, counted once for both.
  Index invalid = can_fall_back || can_try_interior ? count_invalid_hexes(r.mesh) : 0;
  if (can_fall_back && invalid > 0) {
    MeshingOptions again = options;
    again.mesh.surface_quads = options.fallback_surface_quads;
    MeshingResult second = mesh_attempt(structure, surface, again, log);
    FallbackReport fallback{.ran = true, .invalid_first = invalid};
    fallback.invalid_after = count_invalid_hexes(second.mesh);
    fallback.kept = fallback.invalid_after == 0;
    if (fallback.kept) {
      r = std::move(second);
      invalid = 0;
    }
    r.fallback = fallback;
  }
  if (can_try_interior) {
    const double worst = mesh_min_scaled_jacobian(r.mesh);
    if (invalid > 0 || worst < options.fallback_below) {
      MeshingOptions again = options;
      again.mesh.interior_method = options.mesh.interior_method == InteriorMethod::elliptic
                                       ? InteriorMethod::harmonic
                                       : InteriorMethod::elliptic;
      MeshingResult other = mesh_attempt(structure, surface, again, log);
      InteriorFallbackReport f{.ran = true,
                               .interior = again.mesh.interior_method,
                               .invalid_first = invalid,
                               .min_first = worst,
                               .invalid_after = count_invalid_hexes(other.mesh),
                               .min_after = mesh_min_scaled_jacobian(other.mesh)};
      f.kept = f.invalid_after < invalid || (f.invalid_after == invalid && f.min_after > worst);
      if (f.kept) {
        const FallbackReport first_fallback = r.fallback;
        r = std::move(other);
        r.fallback = first_fallback;
      }
      r.interior_fallback = f;
    }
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

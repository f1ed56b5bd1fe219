#include "femesh/mesh/mesh_block_structure.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/error.hpp"
#include "femesh/core/hex_convention.hpp"
#include "femesh/mesh/mesh_fidelity.hpp"
#include "femesh/quality/variant_score.hpp"
#include "femesh/surface/signed_volume.hpp"

namespace femesh {
namespace {

// The exterior block faces' hexes become the layer's hexes on them (their
// nodes, the surface nodes, keep their indices) and the copies are no
// feature nodes.
void layer_provenance(MeshingResult& r, const BoundaryLayer& layer) {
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

// What each node of a freshly generated block mesh may do: exterior nodes
// slide, feature-edge nodes slide only along their curves, structure vertices
// stay (unless hexes cannot be valid otherwise).
std::vector<NodeRole> block_node_roles(const MultiblockMesh& m) {
  std::vector<NodeRole> roles(m.mesh.nodes.size(), NodeRole::free);
  for (size_t n = 0; n < roles.size(); ++n) {
    if (m.mesh.node_on_surface[n] == 0) continue;
    const std::uint8_t f = m.feature_node.empty() ? 0 : m.feature_node[n];
    roles[n] = f == kFeatureEdgeNode       ? NodeRole::on_curve
               : f == kStructureVertexNode ? NodeRole::fixed
                                           : NodeRole::on_surface;
  }
  return roles;
}

// One pass of the pipeline up to (not including) restoring validity and the
// quality report.
MeshingResult mesh_attempt(const BlockStructure& structure, const SurfaceConstraint* surface,
                           const MeshingOptions& options, PhaseLog& log) {
  MeshingResult r;
  static_cast<MultiblockMesh&>(r) = generate_multiblock_mesh(structure, surface, options.mesh, log);
  if (surface == nullptr) return r;
  if (options.abandon_beyond > 0) {
    // The exterior block faces' quads, as the hexes on them have them
    // (hex_convention's face index is the block side's).
    const double apart = log.run("fidelity, projected", [&] {
      std::vector<std::array<Index, 4>> quads;
      for (const ExteriorBlockFace& face : r.exterior_faces)
        for (Index h : face.hexes) {
          const Hex& hex = r.mesh.hexes[h];
          const auto& corners = hex::kFaces[face.side];
          quads.push_back({hex[corners[0]], hex[corners[1]], hex[corners[2]], hex[corners[3]]});
        }
      return boundary_fidelity(surface->surface, surface->index, r.mesh.nodes, quads)
          .worst_relative();
    });
    if (apart > options.abandon_beyond) {
      r.abandoned_at = apart;
      return r;
    }
  }
  // Surface smoothing ran on the block faces, before the interior was
  // interpolated from them.
  PostMeshReport post = run_post_mesh_stages(r.mesh, *surface, block_node_roles(r), {},
                                             post_mesh_options(options), log);
  r.untangle = post.untangle;
  r.guarded = post.guarded;
  r.optimize = std::move(post.optimize);
  r.layer = std::move(post.layer);
  if (post.inserted) layer_provenance(r, *post.inserted);
  r.warnings.insert(r.warnings.end(), post.warnings.begin(), post.warnings.end());
  return r;
}

// The result's quality and summary, the figures every report shows, and its
// score by the acceptance rule, computed from them.
VariantScore measure(MeshingResult& r, double target_volume, PhaseLog& log) {
  r.quality = log.run("quality", [&] { return compute_hex_quality(r.mesh.nodes, r.mesh.hexes); });
  r.summary = summarize_quality(r.quality);
  return score_quality(r.quality, r.summary, target_volume);
}

}  // namespace

PostMeshOptions post_mesh_options(const MeshingOptions& o) {
  return {.untangle = o.untangle,
          .guarded = o.guarded,
          .optimize = o.optimize,
          .optimizer = o.optimizer,
          .release_features = o.release_features,
          .boundary_layer = o.boundary_layer,
          .layer = o.layer,
          .layer_optimizer = o.layer_optimizer,
          .layer_guarded = o.layer_guarded,
          .interior_improvement = o.interior_improvement,
          .interior_optimizer = o.interior_optimizer,
          .interior_search = o.interior_search,
          .surface_search = o.surface_search};
}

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
    throw InputError("seeds",
                     fmt::format("the mesh would have {} hexes ({} in the blocks, {} in the "
                                 "boundary layer), over the limit of {} (about {:.1f} GB of "
                                 "memory); coarsen the seeds (femesh mesh and project new also "
                                 "take --max-elements)",
                                 blocks + layer, blocks, layer, options.max_hexes,
                                 static_cast<double>(blocks + layer) * 250e-9));
  }
  MeshingResult r = mesh_attempt(structure, surface, options, log);
  if (r.abandoned_at) return r;  // auto meshes the grid instead, or this whole again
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
  // Each variant is measured once, as the report will show it; the result's
  // quality is reused for the report unless restore_validity moved nodes.
  const double target_volume = surface != nullptr ? std::abs(signed_volume(surface->surface)) : 0;
  const bool judged = can_fall_back || can_try_interior;
  VariantScore score = judged ? measure(r, target_volume, log) : VariantScore{};
  // While a variant is built, the incumbent's per-hex quality (22 numbers a
  // hex, 190 MB at 10^6 hexes) is not needed: its score decides; it is
  // measured again at the end if it stands.
  auto drop_quality = [](MeshingResult& m) { m.quality = HexQuality{}; };
  if (can_fall_back && score.invalid > 0) {
    drop_quality(r);
    MeshingOptions again = options;
    again.mesh.surface_quads = options.fallback_surface_quads;
    MeshingResult second = mesh_attempt(structure, surface, again, log);
    const VariantScore second_score = measure(second, target_volume, log);
    const FallbackReport fallback = judge_variant(score, second_score);
    if (fallback.kept) {
      r = std::move(second);
      score = second_score;
    }
    r.fallback = fallback;
  }
  if (can_try_interior &&
      (score.invalid > 0 || score.min_scaled_jacobian < options.fallback_below)) {
    drop_quality(r);
    MeshingOptions again = options;
    again.mesh.interior_method = options.mesh.interior_method == InteriorMethod::elliptic
                                     ? InteriorMethod::harmonic
                                     : InteriorMethod::elliptic;
    MeshingResult other = mesh_attempt(structure, surface, again, log);
    const VariantScore other_score = measure(other, target_volume, log);
    InteriorFallbackReport f{judge_variant(score, other_score)};
    f.interior = again.mesh.interior_method;
    if (f.kept) {
      const FallbackReport first_fallback = r.fallback;
      r = std::move(other);
      r.fallback = first_fallback;
      score = other_score;
    }
    r.interior_fallback = f;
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
  const bool measured = r.quality.num_hexes() == static_cast<size_t>(r.mesh.num_hexes());
  if (!judged || r.restore.ran || !measured) measure(r, target_volume, log);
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

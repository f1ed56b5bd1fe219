// The meshing job on a block structure: mesh, repair, improve, measure.
//
// generate_multiblock_mesh, then the stages every mesher shares
// (run_post_mesh_stages, post_mesh_stages.hpp), then the block family's own
// fallbacks (meshing again from other surface quads or another interior).
//
// generate_multiblock_mesh (fitted to the surface if there is one) ->
// node-wise untangling of folded hexes (untangle_hexes: fast, local) ->
// quality-guarded smoothing if asked -> optimization (optimize_hexes: a
// barrier energy over whole regions; on by default) -> the boundary layer
// (pillowing, insert_boundary_layer: on by default) and, on the layered mesh,
// untangling and optimization again with every surface node sliding ->
// quality-guarded smoothing of every node -> the worst hexes improved once
// more with the surface fixed (the volume is what the boundary encloses, so
// it cannot change) -> the worst hexes' nodes searched, surface nodes sliding
// where their hexes are valid, then with the surface fixed -> if hexes are
// left invalid, all of it once more from surface quads whose worst angles
// were opened (fallback_surface_quads) -> if hexes are still invalid or the
// worst is poor, all of it once more with the other interior
// (fallback_interior) -> Verdict quality. Each retry is kept only if the one
// acceptance rule (quality/variant_score.hpp: fewer invalid hexes, then a
// higher minimum scaled Jacobian, then a smaller volume error) finds it better,
// judged on the same quality the report shows. The repair stages need a
// surface: without one the blocks are meshed as they stand. Validity is det J > 0 in the whole
// element (the 27 Bernstein coefficients); what is left invalid becomes a warning, not an error.
//
// Optimization keeps the structure vertices and the feature-edge nodes where
// they are and lets every other surface node slide on the surface. If hexes
// are still invalid after that, they are untangled again (without the
// improvement phase, so released nodes move only near them) with the
// feature-edge nodes sliding too, then with the structure vertices sliding as
// well: a held node moves only where an element cannot be valid otherwise.
// OptimizeSummary has each call's report. With options.restore_validity
// (off by default), hexes still invalid then are mended by letting their
// surface nodes leave the surface as little as needed (restore_validity.hpp;
// a warning says how many and how far). `femesh mesh` (a one-block structure), `femesh project
// build` and the editor's server all run this one function; the server turns optimization off while
// the user drags.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "femesh/blocks/block_structure.hpp"
#include "femesh/core/phase_log.hpp"
#include "femesh/mesh/generate_multiblock_mesh.hpp"
#include "femesh/mesh/guarded_smoothing.hpp"
#include "femesh/mesh/insert_boundary_layer.hpp"
#include "femesh/mesh/optimize_hexes.hpp"
#include "femesh/mesh/post_mesh_stages.hpp"
#include "femesh/mesh/restore_validity.hpp"
#include "femesh/mesh/untangle_hexes.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "femesh/quality/variant_score.hpp"

namespace femesh {

struct MeshingOptions {
  MultiblockMeshOptions mesh{};
  // With a surface: once untangled and optimized, insert one layer of hexes
  // along the whole boundary (insert_boundary_layer.hpp), so that no hex has
  // two faces on the surface, then untangle and optimize again with every
  // surface node sliding. On by default (docs/benchmarks.md).
  bool boundary_layer = true;
  BoundaryLayerOptions layer{};
  // The optimization after the layer. Taking in more hexes in its improvement
  // phase (below scaled Jacobian 0.5 instead of 0.3, and 4 rings) raised the
  // lunate O-grid's minimum from 0.26 to 0.36, but cost the coarse (1.5 mm)
  // oriented lunate 3-4 % of its volume (surface nodes slide off its tips):
  // left at the defaults (docs/benchmarks.md).
  OptimizeOptions layer_optimizer{};
  // Then quality-guarded smoothing of every node, the surface nodes sliding
  // (guarded_smoothing.hpp): on the shared bones, at 20 sweeps, it raised
  // every minimum scaled Jacobian it could (the lunate O-grid's 0.32 -> 0.48)
  // and brought the CT femur's volume from 4.6 % to 1.7 % over; 10 sweeps
  // here and 5 for the search below lose at most 0.014 of the final minima at
  // half the cost (docs/benchmarks.md). Only near the hexes below 0.5 (and
  // the searches below only near those below 0.6; region_below): the rest of
  // a mesh costs one pass of checking.
  GuardedSmoothOptions layer_guarded{.sweeps = 10, .region_below = 0.5};
  // Then the worst hexes improved once more with every surface node fixed:
  // the boundary, and so the volume, stay exactly as they are, while the
  // layer's inner nodes and the interior move (hexes below scaled Jacobian
  // 0.5, 3 rings). This is where the thin layer hexes on a concave or curved
  // patch gain their height. Off with interior_improvement = false.
  bool interior_improvement = true;
  OptimizeOptions interior_optimizer{
      .max_passes = 0, .improve_passes = 3, .improve_below = 0.5, .improve_rings = 3};
  // Last, with the surface still fixed, guarded smoothing whose nodes next
  // to hexes below search_below search for the position that most raises
  // their worst hex (guarded_smoothing.hpp): the barrier energy improves the
  // worst hexes on the whole; this raises the minimum itself.
  GuardedSmoothOptions interior_search{.sweeps = 5, .search_below = 0.6, .region_below = 0.6};
  // Before it, the same search with the surface nodes sliding on the surface
  // (those with every hex around them valid; guarded_smoothing.hpp).
  GuardedSmoothOptions surface_search{.sweeps = 5,
                                      .search_below = 0.6,
                                      .search_only = true,
                                      .surface_search = true,
                                      .region_below = 0.6};
  UntangleOptions untangle{};
  GuardedSmoothOptions guarded{.sweeps = 0};  // off by default
  bool optimize = true;
  OptimizeOptions optimizer{};
  // Release the feature-edge nodes for a second untangling if hexes are left
  // invalid with them fixed.
  bool release_features = true;
  // If hexes are still invalid, let their surface nodes leave the surface as
  // little as makes them valid (restore_validity.hpp). Off by default: on the
  // shared bones it mends only part of what is left (docs/benchmarks.md) and
  // moves boundary nodes off the surface by up to about an element.
  bool restore_validity = false;
  RestoreValidityOptions restore{};
  // If hexes are left invalid (and mesh.surface_quads did not run), the whole
  // pipeline once more with the surface quads' worst angles opened first
  // (improve_surface_quads.hpp), kept if better (variant_score.hpp). Off with
  // sweeps = 0.
  SurfaceQuadOptions fallback_surface_quads{};
  // If the result is still left with invalid hexes, or its worst hex's
  // scaled Jacobian is below fallback_below, the whole pipeline once more
  // with the other interior (harmonic for elliptic, elliptic otherwise),
  // kept if it is better (variant_score.hpp). Neither interior is best everywhere: the elliptic one
  // is valid where the harmonic one folds (the CT femur) but pulls the thin wall of the IA-FEMesh
  // tube to 0.015 where the harmonic one gives 0.140.
  bool fallback_interior = true;
  double fallback_below = 0.1;
  // Refuse structures whose mesh would have more hexes than this, the
  // boundary layer's included (SeedOptions::max_hexes: about 250 bytes per
  // hex through the pipeline, 2e7 hexes about 5 GB).
  std::int64_t max_hexes = 20'000'000;
  // If > 0 (femesh mesh's --method auto sets its tolerance times
  // kAbandonMargin): right after projection and smoothing, before any repair,
  // the mesh is abandoned if its boundary and the surface lie further apart
  // than this fraction of the surface's diagonal. Repair slides boundary
  // nodes along the surface and the layer keeps the boundary, so such a mesh
  // cannot end within auto's tolerance; its untangling, optimization and
  // fallbacks would be spent on a result auto would not take (the default
  // femur: 3 builds, 2/3 of the run). 0: never.
  double abandon_beyond = 0;
};

// The second pass of MeshingOptions::fallback_surface_quads, if it ran.
// Every figure is the one the acceptance rule judged (variant_score.hpp),
// from the same quality the report is made of.
using FallbackReport = VariantTrial;

// The pass of MeshingOptions::fallback_interior, if it ran.
struct InteriorFallbackReport : VariantTrial {
  InteriorMethod interior = InteriorMethod::harmonic;  // the one it tried
};

struct MeshingResult : MultiblockMesh {
  // Set if MeshingOptions::abandon_beyond abandoned the mesh: its boundary's
  // distance from the surface then (the worst of both ways, over the
  // diagonal). The mesh is the projected one, unrepaired and unmeasured.
  std::optional<double> abandoned_at;
  BoundaryLayerReport layer;
  UntangleReport untangle;
  GuardedSmoothReport guarded;
  OptimizeSummary optimize;
  FallbackReport fallback;
  InteriorFallbackReport interior_fallback;
  RestoreValidityReport restore;
  HexQuality quality;
  QualitySummary summary;
  std::vector<std::string> warnings;
};

// The options of the stages after meshing (post_mesh_stages.hpp), as these set them.
PostMeshOptions post_mesh_options(const MeshingOptions& options);

MeshingResult mesh_block_structure(const BlockStructure& structure,
                                   const SurfaceConstraint* surface, const MeshingOptions& options,
                                   PhaseLog& log);

}  // namespace femesh

// The stages that run once a hex mesh with a surface constraint exists, on
// plain data: the mesh, the surface, what each node may do, and options.
//
// [surface smoothing -> harmonic interior, if asked] -> untangle (untangle_hexes) -> guarded
// smoothing if asked -> optimize (optimize_hexes; held nodes released only if hexes stay invalid
// with them held) -> the boundary layer (pillowing, insert_boundary_layer) and, on the layered mesh
// with every surface node sliding: untangle, optimize, guarded smoothing, one more optimization
// kept only if the acceptance rule finds it better (quality/variant_score.hpp), the worst hexes
// improved with the surface fixed, then the searches with the surface nodes sliding and fixed.
// Every mesher ends here: the block family (mesh_block_structure, which adds its own re-meshing
// fallbacks around it) and the overlay grid (mesh_surface_grid). The stages themselves are called,
// never copied.
//
// Surface smoothing belongs to the mesher: the block path smooths on its block
// faces before it interpolates the interior from them; a mesher that has its
// boundary quads can ask for it here first (PostMeshInput::boundary_quads).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/core/phase_log.hpp"
#include "femesh/mesh/guarded_smoothing.hpp"
#include "femesh/mesh/harmonic_nodes.hpp"
#include "femesh/mesh/insert_boundary_layer.hpp"
#include "femesh/mesh/layer_thickness.hpp"
#include "femesh/mesh/optimize_hexes.hpp"
#include "femesh/mesh/smooth_surface_nodes.hpp"
#include "femesh/mesh/surface_constraint.hpp"
#include "femesh/mesh/untangle_hexes.hpp"
#include "femesh/quality/variant_score.hpp"

namespace femesh {

// What a node may do in the stages before the boundary layer (after it every
// surface node slides).
enum class NodeRole : std::uint8_t {
  free = 0,        // an interior node
  on_surface = 1,  // slides on the surface
  on_curve = 2,    // slides only if hexes stay invalid with it held (a feature edge)
  fixed = 3,       // stays unless hexes stay invalid with the curves released too
  // A boundary node not on the surface (over an open surface's hole): held
  // until the layer, never smoothed or projected; node_on_surface 0.
  off_surface = 4,
};

struct PostMeshOptions {
  // Tangential smoothing of the on_surface nodes over boundary_quads, if the
  // input has them (0 iterations: off).
  SmoothOptions surface_smooth{.iterations = 0};
  // Then the free nodes to their discrete harmonic positions (0: off).
  HarmonicOptions interior{.max_iterations = 0, .tolerance = 1e-2};
  // Untangle, guarded smoothing and optimize before the boundary layer. A
  // mesher whose hexes cannot be valid before it (an overlay grid's, with
  // several faces on the surface at every staircase step) turns this off.
  bool improve_before_layer = true;
  UntangleOptions untangle{};
  GuardedSmoothOptions guarded{.sweeps = 0};
  bool optimize = true;
  OptimizeOptions optimizer{};
  bool release_features = true;
  bool boundary_layer = true;
  BoundaryLayerOptions layer{};
  LayerThicknessOptions layer_thickness{};
  OptimizeOptions layer_optimizer{};
  GuardedSmoothOptions layer_guarded{.sweeps = 10};
  bool interior_improvement = true;
  OptimizeOptions interior_optimizer{
      .max_passes = 0, .improve_passes = 3, .improve_below = 0.5, .improve_rings = 3};
  GuardedSmoothOptions interior_search{.sweeps = 5, .search_below = 0.6};
  GuardedSmoothOptions surface_search{
      .sweeps = 5, .search_below = 0.6, .search_only = true, .surface_search = true};
};

struct OptimizeSummary {
  bool ran = false;
  OptimizeReport features_fixed;                    // the first optimization
  std::optional<OptimizeReport> features_released;  // feature edges sliding, if it ran
  std::optional<OptimizeReport> vertices_released;  // every surface node sliding, if it ran
  // The figures of the whole stage: before the first, after the last.
  const OptimizeReport& last() const {
    return vertices_released ? *vertices_released
                             : (features_released ? *features_released : features_fixed);
  }
  Index invalid_before() const { return features_fixed.invalid_before; }
  Index invalid_after() const { return last().invalid_after; }
  double seconds() const {
    return features_fixed.seconds + (features_released ? features_released->seconds : 0) +
           (vertices_released ? vertices_released->seconds : 0);
  }
};

struct BoundaryLayerReport {
  bool inserted = false;
  Index nodes = 0;                         // the inner copies added
  Index hexes = 0;                         // the layer's hexes (the last ones of the mesh)
  UntangleReport untangle;                 // after it
  OptimizeSummary optimize;                // after it, if options.optimize
  GuardedSmoothReport guarded;             // then (sweeps 0: it did not run)
  std::optional<OptimizeSummary> retry;    // then, if hexes were still invalid
  VariantScore retry_before, retry_after;  // ... the rule's figures before and after it
  bool retry_kept = false;                 // ... kept: the rule found it better
  std::optional<OptimizeReport> interior;  // then, surface fixed, if it ran
  GuardedSmoothReport surface_search;      // then, surface nodes sliding (sweeps 0: did not run)
  GuardedSmoothReport search;              // last, surface fixed (sweeps 0: it did not run)
};

struct PostMeshReport {
  SmoothReport surface_smoothing;  // if it ran
  HarmonicReport interior;         // if it ran
  UntangleReport untangle;
  GuardedSmoothReport guarded;
  OptimizeSummary optimize;
  BoundaryLayerReport layer;
  std::optional<BoundaryLayer> inserted;  // the layer's topology, for the mesher's provenance
  std::vector<std::string> warnings;
};

// mesh.node_on_surface is set from roles (every role but free and off_surface). roles: #N.
// boundary_quads: the boundary faces for surface smoothing, or empty.
// Throws InputError if roles has the wrong size.
PostMeshReport run_post_mesh_stages(HexMesh& mesh, const SurfaceConstraint& surface,
                                    const std::vector<NodeRole>& roles,
                                    const std::vector<std::array<Index, 4>>& boundary_quads,
                                    const PostMeshOptions& options, PhaseLog& log);

// Hexes not proven valid (a Bernstein coefficient of det J <= 0), in parallel.
Index count_invalid_hexes(const HexMesh& mesh);

}  // namespace femesh

// The grid method: an all-hex mesh of a closed surface of any genus from an
// overlay grid (mesh-first, as Cubit's Sculpt), with no blocks.
//
// An open surface is capped first (cap_holes: a fan over each boundary loop)
// and the capped one meshed ->
// make_overlay_grid (cubes along the principal axes, or x, y, z) ->
// cells_inside (ray parity, majority of three directions) ->
// make_voxels_manifold (cells added until the boundary is a 2-manifold and
// nothing is one cell thick) -> voxel_hex_mesh -> boundary nodes to their
// closest surface points; those landing on the surface's sharp edges slide
// only along them, those at its corners stay (sharp_edges.hpp) ->
// run_post_mesh_stages (surface smoothing over the boundary quads, the
// harmonic interior, the boundary layer, untangling, optimization, guarded
// smoothing: the stages the block methods run).
//
// The default element size (element_size 0) is the smaller of the size that
// gives SeedOptions' default count in the surface's box and half its
// thinnest part or narrowest gap (thinnest_part.hpp), so that every wall and
// every hole is at least two elements across; raised only until the mesh fits
// max_hexes. Where the size used (given, or raised) leaves the thinnest part
// under 2 elements across, the report says so and where, and a warning
// names the size that would resolve it.
#pragma once

#include <string>

#include "femesh/blocks/fit_block.hpp"
#include "femesh/core/phase_log.hpp"
#include "femesh/mesh/manifold_voxels.hpp"
#include "femesh/mesh/overlay_grid.hpp"
#include "femesh/mesh/post_mesh_stages.hpp"
#include "femesh/mesh/surface_constraint.hpp"
#include "femesh/mesh/thinnest_part.hpp"

namespace femesh {

struct GridMeshOptions {
  double element_size = 0;  // 0: the default above
  BlockAlignment alignment = BlockAlignment::tighter;
  std::int64_t default_num_hexes = 8000;
  std::int64_t max_hexes = 20'000'000;
  PostMeshOptions post{};  // surface_smooth and interior are set here unless given
};

struct GridMeshReport {
  double element_size = 0;
  std::string size_reason;  // how the size was chosen
  Thinness thinness;        // of the surface meshed (capped if it was open)
  OverlayGrid grid;
  Index cells_inside = 0;  // before the repair
  VoxelRepairReport repair;
  Index curve_nodes = 0;   // boundary nodes on a sharp edge of the surface
  Index pinned_nodes = 0;  // ... at a corner of sharp edges
  Index holes_capped = 0;  // an open surface's boundary loops closed before meshing
  // Elements of element_size across the thinnest part or gap (0: none measured).
  double elements_across_thinnest() const {
    const double t = thinness.thinnest();
    return t > 0 && element_size > 0 ? t / element_size : 0;
  }
  // At least 2 across (a tolerance for the size being exactly half).
  bool thin_part_resolved() const {
    const double n = elements_across_thinnest();
    return n == 0 || n >= 2 * (1 - 1e-9);
  }
};

struct GridMesh {
  HexMesh mesh;
  GridMeshReport grid;
  PostMeshReport post;
};

// The element size the default gives (GridMeshReport::size_reason says why).
double default_grid_element_size(const TriangleSurface& surface, const GridMeshOptions& options,
                                 Thinness& thinness, std::string& reason);

// Throws InputError if the surface is empty, the size is not positive, or the
// grid would be over max_hexes cells.
GridMesh mesh_surface_grid(const TriangleSurface& surface, const SurfaceConstraint& constraint,
                           const GridMeshOptions& options, PhaseLog& log);

}  // namespace femesh

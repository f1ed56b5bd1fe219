// The grid method (mesh_surface_grid.hpp) driven by the block methods'
// meshing options, with its quality measured: what `femesh mesh --method
// grid` and a project part meshed by the grid (project "meshing": {"method":
// "grid"}) both run. Surface smoothing and the interior come from
// options.mesh (smooth, interior), the stages from post_mesh_options; the
// untangling and optimization before the boundary layer are skipped (a
// staircase's hexes cannot be valid before the layer frees them).
#pragma once

#include "femesh/mesh/mesh_block_structure.hpp"
#include "femesh/mesh/mesh_surface_grid.hpp"

namespace femesh {

// grid: element size, alignment, counts (its `post` is replaced).
MeshingResult mesh_grid_result(const TriangleSurface& surface, const SurfaceConstraint& constraint,
                               const MeshingOptions& options, const GridMeshOptions& grid,
                               GridMeshReport& report, PhaseLog& log);

}  // namespace femesh

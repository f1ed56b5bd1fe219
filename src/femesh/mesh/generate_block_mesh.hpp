// One building block to a hexahedral mesh fitted to a surface.
//
// Phases (each timed in the PhaseLog):
//   1. structured nodes by the block's trilinear map, `divisions` elements a side;
//   2. every node of the block's outer faces onto the surface (closest point);
//   3. smoothing of those nodes with re-projection: block edges evened out
//      along their own curves, faces by tangential Laplacian with edges fixed;
//   4. interior nodes by transfinite interpolation of the six face grids,
//      then Laplacian smoothing of the interior;
//   5. hexes in VTK / C3D8 order, positively oriented for either handedness.
// With no surface (nullptr) phases 2-3 are skipped: the mesh of the block itself.
// Output provenance: hex_block (= block_id), hex_ijk, node_on_surface.
#pragma once

#include "femesh/blocks/block_corners.hpp"
#include "femesh/blocks/block_divisions.hpp"
#include "femesh/core/phase_log.hpp"
#include "femesh/mesh/hex_mesh.hpp"
#include "femesh/mesh/smooth_surface_nodes.hpp"
#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

struct BlockMeshOptions {
  SmoothOptions smooth{};
  int interior_smooth_iterations = 50;  // Laplacian iterations after transfinite interpolation
  Index block_id = 0;
};

HexMesh generate_block_mesh(const BlockCorners& corners, const Divisions& divisions,
                            const SurfaceConstraint* surface, const BlockMeshOptions& options,
                            PhaseLog& log);

}  // namespace femesh

// One building block to a hexahedral mesh fitted to a surface.
//
// Phases (each timed in the PhaseLog):
//   1. structured nodes by the block's trilinear map, `divisions` elements a side;
//   2. every node of the block's outer faces onto the surface (closest point);
//   3. Laplacian smoothing of those nodes with re-projection;
//   4. interior nodes by transfinite interpolation of the six face grids;
//   5. hexes in VTK / C3D8 order, positively oriented for either handedness.
// With no surface (nullptr) phases 2-3 are skipped: the mesh of the block itself.
// Output provenance: hex_block (= block_id), hex_ijk, node_on_surface.
#pragma once

#include "femesh/blocks/block_corners.hpp"
#include "femesh/blocks/block_divisions.hpp"
#include "femesh/core/phase_log.hpp"
#include "femesh/mesh/hex_mesh.hpp"
#include "femesh/mesh/smooth_surface_nodes.hpp"
#include "femesh/surface/closest_point_index.hpp"

namespace femesh {

struct BlockMeshOptions {
  SmoothOptions smooth{};
  Index block_id = 0;
};

HexMesh generate_block_mesh(const BlockCorners& corners, const Divisions& divisions,
                            const ClosestPointIndex* surface, const BlockMeshOptions& options,
                            PhaseLog& log);

}  // namespace femesh

// The meshing job on a block structure: mesh, repair, measure.
//
// generate_multiblock_mesh (fitted to the surface if there is one) ->
// untangling of folded hexes -> quality-guarded smoothing if asked (both
// surface only: without a surface the blocks are meshed as they stand) ->
// Verdict quality. Untangling that is skipped and
// invalid elements (a corner Jacobian <= 0) become warnings, not errors.
// `femesh mesh` (a one-block structure), `femesh project build` and (later)
// the editor's server all run this one function.
#pragma once

#include <string>
#include <vector>

#include "femesh/blocks/block_structure.hpp"
#include "femesh/core/phase_log.hpp"
#include "femesh/mesh/generate_multiblock_mesh.hpp"
#include "femesh/mesh/guarded_smoothing.hpp"
#include "femesh/mesh/untangle_hexes.hpp"
#include "femesh/quality/hex_quality.hpp"

namespace femesh {

struct MeshingOptions {
  MultiblockMeshOptions mesh{};
  UntangleOptions untangle{};
  GuardedSmoothOptions guarded{.sweeps = 0};  // off by default
};

struct MeshingResult : MultiblockMesh {
  UntangleReport untangle;
  GuardedSmoothReport guarded;
  HexQuality quality;
  QualitySummary summary;
  std::vector<std::string> warnings;
};

MeshingResult mesh_block_structure(const BlockStructure& structure,
                                   const SurfaceConstraint* surface, const MeshingOptions& options,
                                   PhaseLog& log);

}  // namespace femesh

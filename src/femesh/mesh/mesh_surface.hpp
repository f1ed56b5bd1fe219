// The whole one-block job: a surface in, a hex mesh and its quality out.
//
// Surface -> diagnosis (defects become warnings) -> automatic block (fit_block)
// -> seeds (block_divisions) -> a one-block structure (an O-grid of it with
// `ogrid`) -> closest-point index ->
// mesh_block_structure (the multiblock pipeline: project, smooth, interpolate,
// untangle, quality). The CLI's `mesh` and `demo`, the benchmarks and the
// integration tests run this one function; `femesh project` starts from the
// same block (new_project_from_surface).
#pragma once

#include <optional>

#include "femesh/blocks/block_divisions.hpp"
#include "femesh/blocks/edits.hpp"
#include "femesh/blocks/fit_block.hpp"
#include "femesh/mesh/mesh_block_structure.hpp"
#include "femesh/mesh/surface_fit.hpp"
#include "femesh/surface/diagnose_surface.hpp"

namespace femesh {

struct MeshSurfaceOptions {
  FitBlockOptions block{};
  SeedOptions seeds{};
  // If set, the fitted block becomes this O-grid (blocks/ogrid.hpp): a core
  // and a layer of 6 blocks (or 4 around OGrid::axis) before meshing.
  std::optional<OGrid> ogrid;
  MeshingOptions meshing{};
};

struct MeshSurfaceResult : MeshingResult {
  SurfaceDiagnosis diagnosis;
  FittedBlock block;
  Divisions divisions{};  // of the block (the O-grid's and the boundary layer's hexes come on top)
  SurfaceFit fit;         // distance of the surface nodes to the surface, volume against it
};

// The block structure of one fitted block with its three chains seeded.
BlockStructure one_block_structure(const FittedBlock& block, const Divisions& divisions);

MeshSurfaceResult mesh_surface(const TriangleSurface& surface, const MeshSurfaceOptions& options,
                               PhaseLog& log);

}  // namespace femesh

// The whole single-block job: a surface in, a hex mesh and its quality out.
//
// Surface -> diagnosis (defects become warnings) -> automatic block ->
// seeds -> closest-point index -> block mesh (project, smooth, interpolate)
// -> untangling of any folded hexes -> Verdict quality. The CLI's `mesh` and `demo`, the benchmarks
// and the integration tests all run this one function.
#pragma once

#include <string>
#include <vector>

#include "femesh/blocks/fit_block.hpp"
#include "femesh/mesh/generate_block_mesh.hpp"
#include "femesh/mesh/untangle_hexes.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "femesh/surface/diagnose_surface.hpp"

namespace femesh {

struct MeshSurfaceOptions {
  FitBlockOptions block{};
  SeedOptions seeds{};
  BlockMeshOptions mesh{};
  UntangleOptions untangle{};
};

struct MeshSurfaceResult {
  SurfaceDiagnosis diagnosis;
  FittedBlock block;
  Divisions divisions{};
  HexMesh mesh;
  UntangleReport untangle;
  HexQuality quality;
  QualitySummary summary;
  std::vector<std::string> warnings;  // surface defects, invalid elements
};

MeshSurfaceResult mesh_surface(const TriangleSurface& surface, const MeshSurfaceOptions& options,
                               PhaseLog& log);

}  // namespace femesh

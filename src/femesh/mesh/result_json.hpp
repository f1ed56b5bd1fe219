// The JSON summary of a meshing job (the --json output of `femesh mesh`/`demo`):
// surface diagnosis, block, divisions, counts, quality summary, warnings.
#pragma once

#include <nlohmann/json.hpp>

#include "femesh/mesh/mesh_surface.hpp"

namespace femesh {

nlohmann::json result_json(const MeshSurfaceResult& r);

// Iterations the surface and interior smoothing took, and where they stopped.
nlohmann::json smoothing_json(const MultiblockMesh& m);

// Pieces shared by every command that meshes: node, hex and surface-node
// counts, and the untangling report.
nlohmann::json mesh_counts_json(const HexMesh& mesh);
nlohmann::json to_json(const UntangleReport& r);
nlohmann::json to_json(const GuardedSmoothReport& g);
nlohmann::json to_json(const OptimizeReport& o);
nlohmann::json to_json(const OptimizeSummary& o);
nlohmann::json to_json(const RestoreValidityReport& r);
nlohmann::json to_json(const BoundaryLayerReport& r);
nlohmann::json to_json(const VariantTrial& f);  // FallbackReport too
nlohmann::json to_json(const InteriorFallbackReport& f);

// The stages' reports of mesh_block_structure, as keys of one object:
// smoothing, untangle, guarded_smoothing, optimize, boundary_layer, fallback,
// restore_validity, quality, warnings.
nlohmann::json meshing_json(const MeshingResult& r);

}  // namespace femesh

// A conforming hex mesh of a block structure, fitted to a surface.
//
// Nodes are numbered by the topology, once per vertex, edge, face and block
// interior (never by merging coincident coordinates), so blocks that share a
// face share its nodes and neighbouring blocks match node to node. Positions
// are built level by level, each from the one below (as blockMesh does):
//   1. every node by its block's trilinear map;
//   2. with a surface, every node of an exterior face (a face of one block
//      only) onto it by closest-point projection; exterior block edges that are
//      features (the two exterior faces along them belong to one block, i.e. a
//      block's own corner edge) even out along their curves; every other
//      exterior node (face interiors, seams between blocks, vertices where only
//      seams meet) smooths tangentially across block boundaries;
//   3. edges inside the structure: straight between their end vertices;
//   4. interior faces: Coons patches (2D transfinite) of their four edges;
//   5. block interiors: transfinite interpolation of their six faces;
//   6. with a surface, every node not on it to its discrete harmonic position
//      (converged Laplacian smoothing, harmonic_nodes), then with
//      InteriorMethod::elliptic to Winslow's elliptic grid (winslow_nodes).
// Divisions and grading come from the structure's edge seeds (fill_chain_seeds
// first): graded grid lines are geometric series, used by every level. Hexes are positively
// oriented for blocks of either handedness. Cost: O(#nodes) plus the smoothing iterations; nodes
// and hexes are SoA.
#pragma once

#include <cstdint>
#include <optional>
#include <string_view>
#include <vector>

#include "femesh/blocks/block_structure.hpp"
#include "femesh/core/phase_log.hpp"
#include "femesh/mesh/harmonic_nodes.hpp"
#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/improve_surface_quads.hpp"
#include "femesh/mesh/smooth_surface_nodes.hpp"
#include "femesh/mesh/surface_constraint.hpp"
#include "femesh/mesh/winslow_nodes.hpp"

namespace femesh {

// How interior nodes are placed after transfinite interpolation (with a surface).
// Elliptic is the default: Winslow's interior does not fold where the
// harmonic one does over a concave stretch of the surface (the CT femur's
// intercondylar notch: 18 hexes left invalid at the end of the pipeline with
// the harmonic interior, none with the elliptic; docs/benchmarks.md).
enum class InteriorMethod {
  transfinite,  // as interpolated
  harmonic,     // discrete harmonic positions (converged Laplacian)
  elliptic,     // harmonic, then Winslow's elliptic equations (winslow_nodes.hpp)
};
// "transfinite", "harmonic", "elliptic" (the CLI's and the project file's names).
const char* interior_method_name(InteriorMethod m);
std::optional<InteriorMethod> interior_method_from_name(std::string_view name);

// How exterior nodes first reach the surface (project_nodes.hpp).
enum class Projection {
  closest_point,  // each to its closest point
  // Along the grid lines: from each exterior node towards the node across its
  // block when that block's opposite face is inside the structure (an O-grid's
  // radial lines, from the core out), else towards the same grid point of the
  // block shrunk about its centre by line_core (the core an O-grid of the
  // block would have); the first crossing of the surface, or the closest point
  // if there is none. Nodes on several faces take the mean of their targets.
  along_grid_lines,
};

struct MultiblockMeshOptions {
  SmoothOptions smooth{};
  // After smoothing (improve_surface_quads.hpp); off by default, the
  // fallback of MeshingOptions::fallback_surface_quads turns it on.
  SurfaceQuadOptions surface_quads{.sweeps = 0};
  Projection projection = Projection::closest_point;
  double line_core = 0.5;  // along_grid_lines, blocks with no inside face opposite
  InteriorMethod interior_method = InteriorMethod::elliptic;
  HarmonicOptions interior{.max_iterations = 200, .tolerance = 1e-2};
  WinslowOptions winslow{};
};

// An exterior face of a block and the mesh entities on it (for node sets,
// surfaces and loads).
struct ExteriorBlockFace {
  BlockId block;
  int side = 0;              // hex_convention face index
  std::vector<Index> hexes;  // the hexes with a face on it
  std::vector<Index> nodes;  // its nodes, ascending
};

struct MultiblockMesh {
  HexMesh mesh;
  std::vector<ExteriorBlockFace> exterior_faces;
  SmoothReport surface_smoothing;     // iterations spent, and the last RMS move
  SurfaceQuadReport surface_quads;    // the max-min angle search after it
  HarmonicReport interior_smoothing;  // CG iterations, and the final residual
  WinslowReport elliptic;             // with InteriorMethod::elliptic
  Index projection_fallbacks = 0;     // along grid lines: nodes whose line missed the surface
  // With a surface, #N: non-zero for the nodes smoothing kept in place:
  // kFeatureEdgeNode on feature edges (evened out along their curves),
  // kStructureVertexNode at structure vertices. Later stages that move
  // surface nodes should keep them too. Empty without a surface.
  std::vector<std::uint8_t> feature_node;
};

inline constexpr std::uint8_t kFeatureEdgeNode = 1;
inline constexpr std::uint8_t kStructureVertexNode = 2;

// Throws InputError naming the edge if a block edge has no seed, or the block
// if its edges along one axis disagree.
MultiblockMesh generate_multiblock_mesh(const BlockStructure& structure,
                                        const SurfaceConstraint* surface,
                                        const MultiblockMeshOptions& options, PhaseLog& log);

}  // namespace femesh

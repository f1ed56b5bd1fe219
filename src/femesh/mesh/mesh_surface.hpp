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
#include <string>
#include <string_view>

#include "femesh/blocks/block_divisions.hpp"
#include "femesh/blocks/edits.hpp"
#include "femesh/blocks/fit_block.hpp"
#include "femesh/mesh/mesh_block_structure.hpp"
#include "femesh/mesh/mesh_fidelity.hpp"
#include "femesh/mesh/mesh_surface_grid.hpp"
#include "femesh/mesh/surface_fit.hpp"
#include "femesh/surface/diagnose_surface.hpp"

namespace femesh {

// Which mesher: the block family (one block, or its O-grid) or the overlay
// grid (mesh_surface_grid.hpp); auto picks (below).
enum class MeshMethod { automatic, block, ogrid, grid };
// "auto", "block", "ogrid", "grid".
const char* mesh_method_name(MeshMethod m);
std::optional<MeshMethod> mesh_method_from_name(std::string_view name);

struct MeshSurfaceOptions {
  // automatic: a surface whose Euler characteristic is not 2 (a hole through
  // it, or several pieces) goes to the grid at once, for a box has the
  // topology of a ball; otherwise the block method (the O-grid if `ogrid` is
  // set) runs first and stands if every hex is valid, the topology is kept
  // and both distances are within auto_tolerance of the diagonal; else the
  // grid runs and the better of the two stands (valid first, then faithful).
  // The library's default is the block method (what every caller had); the
  // CLI's is automatic.
  MeshMethod method = MeshMethod::block;
  double auto_tolerance = 0.01;
  // The grid method's element size (0: its default, mesh_surface_grid.hpp).
  double grid_element_size = 0;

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
  MeshMethod method = MeshMethod::block;  // the one whose mesh this is
  std::string method_reason;              // why (auto), or "asked for"
  std::optional<GridMeshReport> grid;     // if the grid method ran and stands
  MeshTopology topology;
  MeshFidelity fidelity;
  // Invalid hexes or lost topology: the mesh is still the result, but no success.
  bool acceptable() const { return summary.num_invalid == 0 && topology.kept(); }
};

// The block structure of one fitted block with its three chains seeded.
BlockStructure one_block_structure(const FittedBlock& block, const Divisions& divisions);

MeshSurfaceResult mesh_surface(const TriangleSurface& surface, const MeshSurfaceOptions& options,
                               PhaseLog& log);

}  // namespace femesh

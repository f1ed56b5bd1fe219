#include "femesh/mesh/mesh_surface.hpp"

#include "femesh/blocks/apply_edit.hpp"
#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/error.hpp"

namespace femesh {

BlockStructure one_block_structure(const FittedBlock& block, const Divisions& divisions) {
  BlockStructure s;
  Block b;
  for (int c = 0; c < 8; ++c) b.vertices[c] = s.add_vertex({block.corners[c], false});
  s.add_block(b);
  for (int e = 0; e < 12; ++e) s.seeds[block_edge(b, e)] = EdgeSeed{divisions[e / 4], 1.0};
  return s;
}

MeshSurfaceResult mesh_surface(const TriangleSurface& surface, const MeshSurfaceOptions& options,
                               PhaseLog& log) {
  if (surface.triangles.empty()) throw InputError("surface", "has no triangles");
  MeshSurfaceResult r;
  r.diagnosis = log.run("diagnose surface", [&] { return diagnose_surface(surface); });
  std::vector<std::string> warnings;
  for (const std::string& defect : r.diagnosis.defects()) {
    warnings.push_back("surface defect: " + defect + "; meshing it anyway, check the result");
  }
  r.block = fit_block(surface, options.block);
  r.divisions = block_divisions(r.block.corners, options.seeds);
  const ClosestPointIndex index =
      log.run("build closest-point index", [&] { return ClosestPointIndex(surface); });
  const SurfaceConstraint constraint{surface, index};
  BlockStructure structure = one_block_structure(r.block, r.divisions);
  if (options.ogrid) structure = apply(structure, *options.ogrid);
  MeshingOptions meshing = options.meshing;
  meshing.max_hexes = options.seeds.max_hexes;
  static_cast<MeshingResult&>(r) = mesh_block_structure(structure, &constraint, meshing, log);
  r.warnings.insert(r.warnings.begin(), warnings.begin(), warnings.end());
  r.fit = surface_fit(r.mesh, r.quality, index, r.diagnosis);
  return r;
}

}  // namespace femesh

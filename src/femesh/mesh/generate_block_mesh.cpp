#include "femesh/mesh/generate_block_mesh.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

#include "femesh/core/error.hpp"
#include "femesh/mesh/block_grid.hpp"
#include "femesh/mesh/equalize_edge_chain.hpp"
#include "femesh/mesh/fill_transfinite.hpp"
#include "femesh/mesh/project_nodes.hpp"
#include "femesh/mesh/smooth_interior_nodes.hpp"

namespace femesh {
namespace {

std::vector<Vec3> trilinear_nodes(const BlockCorners& corners, const BlockGrid& g) {
  std::vector<Vec3> nodes(static_cast<size_t>(g.num_nodes()));
  tbb::parallel_for(tbb::blocked_range<Index>(0, g.nk()), [&](const tbb::blocked_range<Index>& r) {
    for (Index k = r.begin(); k != r.end(); ++k) {
      for (Index j = 0; j < g.nj(); ++j) {
        for (Index i = 0; i < g.ni(); ++i) {
          nodes[g.node(i, j, k)] = trilinear_point(corners, double(i) / g.div[0],
                                                   double(j) / g.div[1], double(k) / g.div[2]);
        }
      }
    }
  });
  return nodes;
}

void fill_hexes(const BlockGrid& g, bool flip, Index block_id, HexMesh& mesh) {
  const size_t n = static_cast<size_t>(g.num_hexes());
  mesh.hexes.resize(n);
  mesh.hex_ijk.resize(n);
  mesh.hex_block.assign(n, block_id);
  tbb::parallel_for(tbb::blocked_range<Index>(0, g.div[2]),
                    [&](const tbb::blocked_range<Index>& r) {
                      for (Index k = r.begin(); k != r.end(); ++k) {
                        for (Index j = 0; j < g.div[1]; ++j) {
                          for (Index i = 0; i < g.div[0]; ++i) {
                            const size_t h = static_cast<size_t>(i + g.div[0] * (j + g.div[1] * k));
                            mesh.hexes[h] = g.hex(i, j, k, flip);
                            mesh.hex_ijk[h] = {i, j, k};
                          }
                        }
                      }
                    });
}

}  // namespace

HexMesh generate_block_mesh(const BlockCorners& corners, const Divisions& divisions,
                            const SurfaceConstraint* surface, const BlockMeshOptions& options,
                            PhaseLog& log) {
  for (Index d : divisions) {
    if (d <= 0) throw InputError("--divisions", "every division must be >= 1");
  }
  const double orientation = block_orientation(corners);
  if (!(orientation != 0) || !std::isfinite(orientation)) {
    throw InputError("block", "is degenerate (zero volume): its corners are coplanar or coincide");
  }
  const BlockGrid grid{divisions};
  HexMesh mesh;
  mesh.nodes = log.run("trilinear nodes", [&] { return trilinear_nodes(corners, grid); });
  const std::vector<Index> boundary = grid.boundary_nodes();
  mesh.node_on_surface.assign(mesh.nodes.size(), 0);

  if (surface != nullptr) {
    log.run("project", [&] { project_nodes(surface->index, boundary, mesh.nodes); });
    if (options.smooth.iterations > 0) {
      log.run("smooth", [&] {
        // Block edges first, as curves with fixed ends, then the faces with
        // their edges fixed: each face's grid becomes a discrete harmonic map
        // of its square, which cannot fold the way a free closed grid can.
        // The block's edges keep the curves that closest-point projection gave
        // them (supporting curves, where the surface is convex across the
        // edge, the one place an edge hex can be valid) and only even out
        // along them; then each face smooths with its edges fixed, towards a
        // discrete harmonic map of its square.
        for (int e = 0; e < 12; ++e)
          equalize_edge_chain(surface->index, grid.edge_chain(e), 5, mesh.nodes);
        const NodeAdjacency adjacency =
            quad_edge_adjacency(grid.num_nodes(), grid.boundary_quads());
        smooth_surface_nodes(*surface, adjacency, grid.face_interior_nodes(), options.smooth,
                             mesh.nodes);
      });
    }
    for (Index n : boundary) mesh.node_on_surface[n] = 1;
  }
  log.run("interpolate interior", [&] { fill_transfinite(grid, mesh.nodes); });
  log.run("smooth interior",
          [&] { smooth_interior_nodes(grid, options.interior_smooth_iterations, mesh.nodes); });
  log.run("hexes", [&] { fill_hexes(grid, orientation < 0, options.block_id, mesh); });
  return mesh;
}

}  // namespace femesh

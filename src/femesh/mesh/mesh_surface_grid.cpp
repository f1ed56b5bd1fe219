#include "femesh/mesh/mesh_surface_grid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "femesh/core/error.hpp"
#include "femesh/mesh/project_nodes.hpp"
#include "femesh/mesh/sharp_edges.hpp"
#include "femesh/mesh/voxel_hex_mesh.hpp"
#include "femesh/surface/cap_holes.hpp"
#include "femesh/surface/signed_volume.hpp"

namespace femesh {
namespace {

// Cells the mesh would have at size h: the volume over h^3 plus one layer
// hex per boundary quad (about area / h^2).
double expected_hexes(double volume, double area, double h) {
  return volume / (h * h * h) + area / (h * h);
}

}  // namespace

double default_grid_element_size(const TriangleSurface& surface, const GridMeshOptions& options,
                                 Thinness& thinness, std::string& reason) {
  const FittedBlock box = fit_block(surface, {.alignment = options.alignment});
  const double box_volume = box.extent[0] * box.extent[1] * box.extent[2];
  // The count is of cells inside the shape (a femur fills a tenth of its box).
  const double enclosed = std::abs(signed_volume(surface));
  const double volume = enclosed > 0 && enclosed < box_volume ? enclosed : box_volume;
  const double by_count =
      std::cbrt(volume / double(std::max<std::int64_t>(1, options.default_num_hexes)));
  thinness = thinnest_part(surface);
  const double thin = thinness.thinnest();
  double h = by_count;
  reason = fmt::format("about {} cells inside the surface", options.default_num_hexes);
  if (thin > 0 && thin / 2 < h) {
    h = thin / 2;
    reason = fmt::format("the thinnest part ({:.3g} across) 2 elements across", thin);
  }
  // Within the element limit: the box bounds the volume, its faces the area.
  const double area = 2 * (box.extent[0] * box.extent[1] + box.extent[1] * box.extent[2] +
                           box.extent[2] * box.extent[0]);
  if (expected_hexes(volume, area, h) > double(options.max_hexes)) {
    while (expected_hexes(volume, area, h) > double(options.max_hexes)) h *= 1.05;
    reason += ", raised to fit --max-elements";
  }
  return h;
}

GridMesh mesh_surface_grid(const TriangleSurface& open_surface,
                           const SurfaceConstraint& open_constraint, const GridMeshOptions& options,
                           PhaseLog& log) {
  if (open_surface.triangles.empty()) throw InputError("surface", "has no triangles");
  // An open surface is meshed closed: its holes capped (cap_holes.hpp).
  TriangleSurface capped = open_surface;
  const Index holes = cap_holes(capped);
  std::optional<ClosestPointIndex> capped_index;
  if (holes > 0) capped_index.emplace(capped);
  const TriangleSurface& surface = holes > 0 ? capped : open_surface;
  const SurfaceConstraint constraint =
      holes > 0 ? SurfaceConstraint{capped, *capped_index} : open_constraint;
  GridMesh out;
  GridMeshReport& g = out.grid;
  g.holes_capped = holes;
  if (options.element_size > 0) {
    g.element_size = options.element_size;
    g.size_reason = "given";
    g.thinness = log.run("thinnest part", [&] { return thinnest_part(surface); });
  } else {
    g.element_size = log.run("element size", [&] {
      return default_grid_element_size(surface, options, g.thinness, g.size_reason);
    });
  }
  g.grid = make_overlay_grid(surface, g.element_size, options.alignment, options.max_hexes);
  std::vector<std::uint8_t> keep =
      log.run("cells inside", [&] { return cells_inside(g.grid, surface); });
  g.cells_inside = static_cast<Index>(std::count(keep.begin(), keep.end(), std::uint8_t{1}));
  if (g.cells_inside == 0) {
    throw InputError("surface", fmt::format("encloses no cell of the overlay grid at element size "
                                            "{:.3g} (an open surface, or a smaller size needed)",
                                            g.element_size));
  }
  g.repair = log.run("manifold cells", [&] {
    const OverlayGrid& grid = g.grid;
    const Index ni = grid.cells[0], nj = grid.cells[1];
    return make_voxels_manifold(grid.cells, keep, [&](std::int64_t c) {
      const Index i = static_cast<Index>(c % ni), j = static_cast<Index>(c / ni % nj),
                  k = static_cast<Index>(c / (std::int64_t(ni) * nj));
      return constraint.index.closest(grid.cell_centre(i, j, k)).distance_squared;
    });
  });
  HexMesh& mesh = out.mesh;
  mesh = log.run("grid hexes", [&] { return voxel_hex_mesh(g.grid, keep); });
  std::vector<Index> boundary;
  for (Index n = 0; n < mesh.num_nodes(); ++n)
    if (mesh.node_on_surface[n]) boundary.push_back(n);
  // Boundary nodes to the surface, and what they may do there.
  std::vector<NodeRole> roles(mesh.nodes.size(), NodeRole::free);
  log.run("project", [&] {
    project_nodes(constraint.index, boundary, mesh.nodes);
    const SharpEdges sharp(constraint);
    for (Index n : boundary) {
      roles[n] = NodeRole::on_surface;
      if (sharp.empty()) continue;
      const auto hit = constraint.index.closest(mesh.nodes[n]);
      switch (sharp.locate(hit.point, hit.triangle).place) {
        case SharpEdges::Place::on_edge:
          roles[n] = NodeRole::on_curve;
          ++g.curve_nodes;
          break;
        case SharpEdges::Place::pinned:
          roles[n] = NodeRole::fixed;
          ++g.pinned_nodes;
          break;
        case SharpEdges::Place::off:
          break;
      }
    }
  });
  PostMeshOptions post = options.post;
  const auto quads = boundary_quads(mesh.hexes);
  out.post = run_post_mesh_stages(mesh, constraint, roles, quads, post, log);
  if (!g.thin_part_resolved()) {
    const Vec3 at = g.thinness.thinnest_at();
    out.post.warnings.push_back(fmt::format(
        "the thinnest part or narrowest gap ({:.3g} across, at {:.4g}, {:.4g}, {:.4g}) is {:.2g} "
        "elements of {:.3g} across, under 2; give --element-size {:.3g}{} to resolve it",
        g.thinness.thinnest(), at[0], at[1], at[2], g.elements_across_thinnest(), g.element_size,
        g.thinness.thinnest() / 2,
        g.size_reason.find("--max-elements") != std::string::npos ? " and a larger --max-elements"
                                                                  : ""));
  }
  if (g.repair.left > 0) {
    out.post.warnings.push_back(fmt::format(
        "{} places of the overlay grid's cells are still not manifold after {} repair passes",
        g.repair.left, g.repair.passes));
  }
  return out;
}

}  // namespace femesh

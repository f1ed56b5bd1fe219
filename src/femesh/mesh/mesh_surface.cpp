#include "femesh/mesh/mesh_surface.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "femesh/blocks/apply_edit.hpp"
#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/error.hpp"
#include "femesh/mesh/grid_meshing.hpp"
#include "femesh/quality/variant_score.hpp"
#include "femesh/surface/cap_holes.hpp"
#include "femesh/surface/signed_volume.hpp"

namespace femesh {
namespace {

// --method auto abandons a block whose projected boundary lies more than this
// times its tolerance from the surface (MeshingOptions::abandon_beyond). On
// the six shared surfaces the finished block lay never nearer than the
// projected one (2026-12-22, % of the diagonal, projected -> finished: femur
// 1.23 -> 1.50, CT femur 0.88 -> 2.08, IA-FEMesh bone 5.70 -> 5.81, lunate
// 1.64 -> 1.72, open phalanx 1.21 -> 1.41, phalanx 0.45 -> 0.54): repair
// slides the boundary nodes along the surface, the layer keeps them.
constexpr double kAbandonMargin = 1.0;

// The block family: one block, or its O-grid.
void mesh_by_blocks(const TriangleSurface& surface, const SurfaceConstraint& constraint,
                    const MeshSurfaceOptions& options, bool ogrid, MeshSurfaceResult& r,
                    PhaseLog& log) {
  r.block = fit_block(surface, options.block);
  r.divisions = block_divisions(r.block.corners, options.seeds);
  BlockStructure structure = one_block_structure(r.block, r.divisions);
  if (ogrid) structure = apply(structure, options.ogrid.value_or(OGrid{}));
  MeshingOptions meshing = options.meshing;
  meshing.max_hexes = options.seeds.max_hexes;
  static_cast<MeshingResult&>(r) = mesh_block_structure(structure, &constraint, meshing, log);
  r.method = ogrid ? MeshMethod::ogrid : MeshMethod::block;
}

// Topology and fidelity of r's mesh.
void measure(const TriangleSurface& surface, const ClosestPointIndex& index, MeshSurfaceResult& r,
             PhaseLog& log) {
  r.topology = log.run("topology", [&] { return mesh_topology(surface, r.mesh); });
  r.fidelity = log.run("fidelity", [&] { return mesh_fidelity(surface, index, r.mesh); });
  r.fit = surface_fit(r.mesh, r.quality, index, r.diagnosis);
}

bool faithful(const MeshSurfaceResult& r, double tolerance) {
  return r.fidelity.worst_relative() <= tolerance;
}

// Why a result is not accepted by auto, in words ("" if it is).
std::string shortfall(const MeshSurfaceResult& r, double tolerance) {
  std::vector<std::string> why;
  if (r.summary.num_invalid > 0)
    why.push_back(fmt::format("{} invalid hexes", r.summary.num_invalid));
  if (!r.topology.kept()) {
    why.push_back(fmt::format("the boundary's Euler characteristic {} is not the surface's {}",
                              r.topology.boundary_euler, r.topology.surface_euler));
  }
  if (!faithful(r, tolerance)) {
    why.push_back(fmt::format("the surface and the mesh lie up to {:.2f} % of the diagonal apart",
                              100 * r.fidelity.worst_relative()));
  }
  std::string s;
  for (size_t i = 0; i < why.size(); ++i) s += (i ? ", " : "") + why[i];
  return s;
}

// How many of auto's requirements r misses (shortfall's: no invalid hex, the
// topology kept, within auto_tolerance of the surface).
int requirements_missed(const MeshSurfaceResult& r, double tolerance) {
  return int(r.summary.num_invalid > 0) + int(!r.topology.kept()) + int(!faithful(r, tolerance));
}

// Better for auto: a result that misses fewer of auto's requirements, else
// the one acceptance rule (quality/variant_score.hpp: fewer invalid hexes, a
// higher minimum scaled Jacobian, a smaller volume error), on the quality the
// report shows.
bool better(const MeshSurfaceResult& a, const MeshSurfaceResult& b, const TriangleSurface& surface,
            double tolerance) {
  const int missed_a = requirements_missed(a, tolerance),
            missed_b = requirements_missed(b, tolerance);
  if (missed_a != missed_b) return missed_a < missed_b;
  const double target = std::abs(signed_volume(surface));
  return better_variant(score_quality(a.quality, a.summary, target),
                        score_quality(b.quality, b.summary, target));
}

// The grid's cube size for as many cells in the surface's volume as the
// divisions give the block (all of whose hexes lie inside once projected).
double grid_size_for(const TriangleSurface& surface, const Divisions& d) {
  const double cells = double(d[0]) * double(d[1]) * double(d[2]);
  return std::cbrt(std::abs(signed_volume(surface)) / std::max(cells, 1.0));
}

// The grid method, with the meshing options' stages, measured. At the
// default size, a mesh that is invalid or not faithful (auto_tolerance) is
// made again with cells 0.75 times as large, up to 3 times and within the
// element limit, while that does better.
void mesh_by_grid(const TriangleSurface& surface, const SurfaceConstraint& constraint,
                  const MeshSurfaceOptions& options, MeshSurfaceResult& r, PhaseLog& log) {
  GridMeshOptions g;
  g.element_size = options.grid_element_size;
  if (g.element_size <= 0 && options.seeds.element_size)
    g.element_size = *options.seeds.element_size;
  g.alignment = options.block.alignment;
  g.default_num_hexes = options.seeds.default_num_hexes;
  g.max_hexes = options.seeds.max_hexes;
  const bool refine = g.element_size <= 0;
  // An open surface is meshed, and measured, with its holes capped.
  TriangleSurface capped = surface;
  const Index holes = cap_holes(capped);
  std::optional<ClosestPointIndex> capped_index;
  if (holes > 0) capped_index.emplace(capped);
  const TriangleSurface& meshed = holes > 0 ? capped : surface;
  const SurfaceConstraint on = holes > 0 ? SurfaceConstraint{capped, *capped_index} : constraint;
  auto attempt = [&](MeshSurfaceResult& out) {
    GridMeshReport report;
    static_cast<MeshingResult&>(out) =
        mesh_grid_result(meshed, on, options.meshing, g, report, log);
    report.holes_capped = holes;
    out.block = fit_block(surface, {.alignment = options.block.alignment});
    out.divisions = report.grid.cells;
    out.grid = std::move(report);
    out.method = MeshMethod::grid;
    measure(meshed, on.index, out, log);
  };
  attempt(r);
  for (int k = 0; refine && k < 3 && !shortfall(r, options.auto_tolerance).empty(); ++k) {
    const double h = 0.75 * r.grid->element_size;
    const double cells = double(r.mesh.num_hexes()) * std::pow(r.grid->element_size / h, 3);
    if (cells > double(options.seeds.max_hexes)) break;
    g.element_size = h;
    MeshSurfaceResult finer;
    finer.diagnosis = r.diagnosis;
    attempt(finer);
    if (!better(finer, r, meshed, options.auto_tolerance)) break;
    finer.grid->size_reason =
        fmt::format("{}; refined to {:.3g}, for at {:.3g} the mesh had {}", r.grid->size_reason, h,
                    r.grid->element_size, shortfall(r, options.auto_tolerance));
    r = std::move(finer);
  }
}

}  // namespace

const char* mesh_method_name(MeshMethod m) {
  switch (m) {
    case MeshMethod::automatic:
      return "auto";
    case MeshMethod::block:
      return "block";
    case MeshMethod::ogrid:
      return "ogrid";
    case MeshMethod::grid:
      return "grid";
  }
  return "?";
}

std::optional<MeshMethod> mesh_method_from_name(std::string_view name) {
  for (MeshMethod m :
       {MeshMethod::automatic, MeshMethod::block, MeshMethod::ogrid, MeshMethod::grid})
    if (name == mesh_method_name(m)) return m;
  return std::nullopt;
}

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
  SurfaceDiagnosis diagnosis =
      log.run("diagnose surface", [&] { return diagnose_surface(surface); });
  std::vector<std::string> warnings;
  for (const std::string& defect : diagnosis.defects()) {
    warnings.push_back("surface defect: " + defect + "; meshing it anyway, check the result");
  }
  const ClosestPointIndex index =
      log.run("build closest-point index", [&] { return ClosestPointIndex(surface); });
  const SurfaceConstraint constraint{surface, index};
  if (options.method == MeshMethod::grid && options.ogrid) {
    throw InputError("--ogrid", "is --method ogrid; it contradicts --method grid");
  }
  MeshSurfaceResult r;
  r.diagnosis = diagnosis;
  const bool ogrid = options.method == MeshMethod::ogrid ||
                     (options.method != MeshMethod::grid && options.ogrid.has_value());
  const char* block_name = ogrid ? "O-grid" : "block";
  switch (options.method) {
    case MeshMethod::block:
    case MeshMethod::ogrid:
      mesh_by_blocks(surface, constraint, options, ogrid, r, log);
      r.method_reason = "asked for";
      measure(surface, index, r, log);
      break;
    case MeshMethod::grid:
      mesh_by_grid(surface, constraint, options, r, log);
      r.method_reason = "asked for";
      break;
    case MeshMethod::automatic: {
      // Divisions given are the resolution asked for: where the grid runs,
      // it gets as many cubes in the surface's volume as the block's hexes.
      auto grid_at = [&](const Divisions& d, MeshSurfaceResult& out) {
        MeshSurfaceOptions g = options;
        const bool from_divisions = options.seeds.divisions && options.grid_element_size <= 0;
        if (from_divisions) g.grid_element_size = grid_size_for(surface, d);
        mesh_by_grid(surface, constraint, g, out, log);
        if (from_divisions && out.grid) {
          out.grid->size_reason = fmt::format(
              "as many cubes in the surface's volume as the divisions {}x{}x{} give the block",
              d[0], d[1], d[2]);
        }
      };
      // The genus first: a box cannot keep a hole.
      const Index chi = surface_euler_characteristic(surface);
      if (chi != 2) {
        const Divisions d =
            options.seeds.divisions
                ? block_divisions(fit_block(surface, options.block).corners, options.seeds)
                : Divisions{};
        grid_at(d, r);
        r.method_reason = fmt::format(
            "the surface's Euler characteristic is {} (a ball's is 2: it has {}), which a {} "
            "cannot keep",
            chi, chi < 2 ? "a hole through it or several pieces" : "several pieces", block_name);
        break;
      }
      // A block whose projected boundary already lies off the surface beyond
      // auto's tolerance is abandoned before repair (abandon_beyond) for the
      // grid; only if the grid misses a requirement is the block built whole.
      std::optional<MeshSurfaceResult> grid_first;
      MeshSurfaceOptions probed = options;
      probed.meshing.abandon_beyond = kAbandonMargin * options.auto_tolerance;
      mesh_by_blocks(surface, constraint, probed, ogrid, r, log);
      if (r.abandoned_at) {
        const double apart = *r.abandoned_at;
        MeshSurfaceResult grid;
        grid.diagnosis = diagnosis;
        grid_at(r.divisions, grid);
        const std::string grid_missing = shortfall(grid, options.auto_tolerance);
        if (grid_missing.empty()) {
          grid.method_reason = fmt::format(
              "the projected {} lay {:.2f} % of the diagonal from the surface before repair (over "
              "{:.3g} %), which repair cannot mend; the grid{} is valid, keeps the topology and "
              "lies within {:.3g} %",
              block_name, 100 * apart, 100 * probed.meshing.abandon_beyond,
              options.seeds.divisions ? ", with as many cells as the divisions give the block,"
                                      : "",
              100 * options.auto_tolerance);
          r = std::move(grid);
          break;
        }
        grid_first = std::move(grid);
        r = MeshSurfaceResult{};
        r.diagnosis = diagnosis;
        mesh_by_blocks(surface, constraint, options, ogrid, r, log);
      }
      measure(surface, index, r, log);
      if (options.seeds.divisions) {
        // Divisions are the block's: its projection lay on the surface, or
        // the grid at their resolution missed a requirement too; the block
        // they were given for stands, whatever it misses.
        r.method_reason =
            grid_first ? fmt::format(
                             "divisions of the block were given (the grid at their resolution "
                             "had {})",
                             shortfall(*grid_first, options.auto_tolerance))
                       : "divisions of the block were given";
        break;
      }
      const std::string missing = shortfall(r, options.auto_tolerance);
      if (missing.empty()) {
        r.method_reason = fmt::format(
            "the {} mesh is valid, keeps the topology and lies within {:.3g} % of the diagonal",
            block_name, 100 * options.auto_tolerance);
        break;
      }
      MeshSurfaceResult grid;
      if (grid_first) {
        grid = std::move(*grid_first);
      } else {
        grid.diagnosis = diagnosis;
        grid_at(r.divisions, grid);
      }
      if (better(grid, r, surface, options.auto_tolerance)) {
        grid.method_reason =
            fmt::format("the {} mesh had {}; the grid did better", block_name, missing);
        r = std::move(grid);
      } else {
        r.method_reason = fmt::format("the {} mesh had {}, but the grid did no better ({})",
                                      block_name, missing, shortfall(grid, options.auto_tolerance));
      }
      break;
    }
  }
  r.warnings.insert(r.warnings.begin(), warnings.begin(), warnings.end());
  if (!r.topology.kept()) {
    r.warnings.push_back(fmt::format(
        "the topology was not kept: the mesh boundary's Euler characteristic is {}, the "
        "surface's {} (a hole filled or a part lost; try --method grid or a smaller size)",
        r.topology.boundary_euler, r.topology.surface_euler));
  }
  return r;
}

}  // namespace femesh

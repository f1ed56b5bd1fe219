// Issue 4's targets on every shared surface (../shared/data/surfaces; skipped
// when absent), with the default pipeline and with --ogrid, as `femesh mesh`
// runs them: every element valid (27 Bernstein coefficients of det J
// positive), boundary nodes on the surface (<= 1e-6 of the bounding-box
// diagonal, brute force over the triangles), the volume (exact, the integral
// of det J) within 3 % of the enclosed one, and the boundary layer's
// topology: every hex with a node on the surface has exactly one face there.
//
// Every target is met (since 2026-12-15: the tighter box and the elliptic
// interior by default); max_invalid and the minimum scaled Jacobians are
// bounds a regression would fail.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <filesystem>
#include <map>
#include <optional>
#include <set>

#include "femesh/core/element_faces.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/quality/check_hex_topology.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"
#include "femesh/surface/closest_point_on_triangle.hpp"
#include "femesh/surface/read_surface.hpp"
#include "support/boundary_distance.hpp"
#include "support/edge_lengths.hpp"
#include "support/sanitized_run.hpp"

namespace femesh {
namespace {

const std::filesystem::path kData = FEMESH_SHARED_DATA;

struct Case {
  std::string name, file;
  double scale = 1;
  bool ogrid = false;
  bool axis_aligned = false;   // --axis-aligned: the bounding box, not the principal axes
  Index max_invalid = 0;       // 0: the target; else the figure reached, not to get worse
  bool check_volume = true;    // false where the enclosed volume is not the bone's
  double min_scaled_jacobian;  // at least this: docs/benchmarks.md's figure minus 0.05
  // Where set: whether the result is the first fallback's second build
  // (FallbackReport; valid only through it) or the other interior's.
  std::optional<bool> by_fallback, by_interior_fallback;
  // The defaults until 2026-12-15 (the axis-aligned box, the harmonic
  // interior), where their first build fails and the fallback mends it.
  bool old_defaults = false;
};

void PrintTo(const Case& c, std::ostream* os) { *os << c.name; }

class DefaultPipeline : public ::testing::TestWithParam<Case> {};

// The rows at default options: shortest edge / median edge at least, and the
// largest edge ratio (longest / shortest of the 12 edges) of the hexes with
// a node on the surface at most. Issue 18's targets are 0.2 and 6; these are
// the figures of 2026-12-22 (the layer's thickness restored,
// layer_thickness.hpp) with 20 % / 25 % of slack, bounds a regression fails.
// The phalanx and the lunate's shortest edges are layer edges (0.014 and
// 0.10 before the restoration); the others' are not the layer's.
// Issue 18's targets themselves are checked on the rows that meet them
// (targets_met; a listed row that meets them unflagged fails too); on
// 2026-12-22 no default row does, the lunate's O-grid does
// (docs/pipeline.md, "Thickness": shortest / median, boundary edge ratio):
// phalanx 0.107, 14.5 (0.114, 13.6 since the pre-layer seed rule,
// optimize_hexes' improve_max_surface_faces); lowres_open
// 0.0028, 477; lunate 0.104, 13.6 (0.152, 8.02 since it); femur 0.00036, 9134; ct_femur 0.0018,
// 3570; iafemesh_surface2 0.00045, 1049. The femurs', the IA-FEMesh
// bone's and the open phalanx's worst edges are not the layer's: surface quads collapsed where the
// box's corners and edges project, the copies' edges behind them, interior
// edges at the bones' ends.
struct LayerFigures {
  double shortest_over_median, boundary_edge_ratio;
  bool targets_met = false;
};
constexpr double kShortestOverMedianTarget = 0.2, kBoundaryEdgeRatioTarget = 6;
const std::map<std::string, LayerFigures> kLayerFigures = {
    {"phalanx", {0.8 * 0.114, 1.25 * 13.64}},
    {"lowres_open", {0.8 * 0.0028, 1.25 * 477.2}},
    {"lunate", {0.8 * 0.152, 1.25 * 8.02}},
    {"femur", {0.8 * 0.000355, 1.25 * 9134}},
    {"ct_femur", {0.8 * 0.00182, 1.25 * 3570}},
    {"iafemesh_surface2", {0.8 * 0.000447, 1.25 * 1049}},
    // Not a default row, but one that meets both targets (2026-12-22: 0.245,
    // 5.82): pinned so that losing them fails.
    {"lunate_ogrid", {0.8 * 0.245, 1.25 * 5.82, true}},
};

// Under the sanitizers (support/sanitized_run.hpp): one row per distinct code
// path, the cheapest (the default box, the O-grid, the axis-aligned box and
// both, an open surface), at a quarter of the default hexes, checked for what
// holds at any size: every hex valid where the row's are, the report's count
// true, conformity, the layer's promise, the nodes on the surface and the
// volume. The pinned minimum scaled Jacobians and edge figures are the
// Release build's at the default size, checked there. Not the old defaults'
// row: its fallback needs the default size (at a quarter the first build is
// valid) and took 830 s there; both fallbacks run under the sanitizers in
// Cli.CommandLine's O-grid case, whose first build is invalid.
const std::set<std::string> kSanitizedRows = {"lunate", "lunate_ogrid", "lunate_axis_aligned",
                                              "lunate_ogrid_axis_aligned", "lowres_open"};

TEST_P(DefaultPipeline, MeetsTheTargets) {
  const Case& c = GetParam();
  const bool sanitized = test::sanitized_run();
  if (sanitized && !kSanitizedRows.contains(c.name))
    GTEST_SKIP() << "sanitized run: its code path is another row's (kSanitizedRows)";
  const auto path = kData / "surfaces" / c.file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  const LoadedSurface loaded = read_surface(path, {.scale = c.scale});
  MeshSurfaceOptions options;  // the defaults of `femesh mesh`
  if (sanitized) options.seeds.default_num_hexes = test::kSanitizedDefaultNumHexes;
  if (c.ogrid) options.ogrid = OGrid{};
  if (c.axis_aligned) options.block.alignment = BlockAlignment::axes;
  if (c.old_defaults) {
    options.block.alignment = BlockAlignment::axes;
    options.meshing.mesh.interior_method = InteriorMethod::harmonic;
  }
  PhaseLog log;
  const MeshSurfaceResult r = mesh_surface(loaded.surface, options, log);

  Index invalid = 0;
  double volume = 0;
  for (Index h = 0; h < r.mesh.num_hexes(); ++h) {
    HexCorners x;
    for (int k = 0; k < 8; ++k) x[k] = r.mesh.nodes[r.mesh.hexes[h][k]];
    invalid += min_jacobian_bound(x) <= 0;
    volume += exact_hex_volume(x);
  }
  EXPECT_EQ(invalid, r.summary.num_invalid);
  EXPECT_LE(invalid, c.max_invalid);
  // The fallback runs only where the first build leaves hexes invalid, and
  // is kept only if it leaves none.
  if (c.by_fallback) EXPECT_EQ(r.fallback.kept, *c.by_fallback);
  if (r.fallback.kept) EXPECT_GT(r.fallback.first.invalid, 0);
  if (r.fallback.ran && !r.fallback.kept) EXPECT_EQ(invalid, r.fallback.first.invalid);
  if (!r.fallback.ran) EXPECT_EQ(r.fallback.first.invalid, 0);
  // The other interior runs only where the result is invalid or poor, and
  // is kept only if better; either way the result is the better of the two.
  if (c.by_interior_fallback) EXPECT_EQ(r.interior_fallback.kept, *c.by_interior_fallback);
  if (r.interior_fallback.ran) {
    EXPECT_TRUE(r.interior_fallback.first.invalid > 0 ||
                r.interior_fallback.first.min_scaled_jacobian < 0.1);
    const auto& f = r.interior_fallback;
    EXPECT_EQ(r.summary.num_invalid, f.kept ? f.after.invalid : f.first.invalid);
    // (Verdict's also looks at the centre: at most the corners' minimum.)
    EXPECT_LE(r.summary[HexMetric::scaled_jacobian].min,
              (f.kept ? f.after : f.first).min_scaled_jacobian + 1e-12);
  }
  if (c.max_invalid == 0) EXPECT_GE(r.summary[HexMetric::scaled_jacobian].min, 0.0);
  if (!sanitized) EXPECT_GE(r.summary[HexMetric::scaled_jacobian].min, c.min_scaled_jacobian);

  // Conforming, closed, and the layer's promise.
  ASSERT_TRUE(r.layer.inserted);
  const HexTopologyReport t = check_hex_topology(r.mesh);
  EXPECT_EQ(t.num_faces_shared_by_more_than_two, 0);
  EXPECT_TRUE(t.boundary_closed());
  std::vector<int> faces_on(r.mesh.hexes.size(), 0);
  for (const ElementFace& f : boundary_element_faces(r.mesh.hexes)) ++faces_on[f.element];
  for (Index h = 0; h < r.mesh.num_hexes(); ++h) {
    const bool touches = std::any_of(r.mesh.hexes[h].begin(), r.mesh.hexes[h].end(),
                                     [&](Index n) { return r.mesh.node_on_surface[n] != 0; });
    ASSERT_EQ(faces_on[h], touches ? 1 : 0) << "hex " << h;
  }

  const double diag = loaded.surface.bounds().diagonal();
  EXPECT_LE(test::max_boundary_distance(r.mesh, loaded.surface), 1e-6 * diag);
  EXPECT_LE(r.fit.relative_distance, 1e-6);
  if (c.check_volume) EXPECT_NEAR(volume / r.diagnosis.enclosed_volume, 1.0, 0.03);
  // The boundary layer of controlled thickness (issue 18): at default
  // options, the shortest edge against the median and the boundary hexes'
  // largest edge ratio (kLayerFigures).
  const test::EdgeFigures edges = test::edge_figures(r.mesh);
  if (const auto it = kLayerFigures.find(c.name); it != kLayerFigures.end() && !sanitized) {
    EXPECT_GE(edges.shortest / edges.median, it->second.shortest_over_median);
    EXPECT_LE(edges.boundary_max_edge_ratio, it->second.boundary_edge_ratio);
    if (it->second.targets_met) {
      EXPECT_GE(edges.shortest / edges.median, kShortestOverMedianTarget);
      EXPECT_LE(edges.boundary_max_edge_ratio, kBoundaryEdgeRatioTarget);
    } else {
      // A row that reaches both is pinned as reaching them (targets_met), so
      // that losing them again fails.
      EXPECT_FALSE(edges.shortest / edges.median >= kShortestOverMedianTarget &&
                   edges.boundary_max_edge_ratio <= kBoundaryEdgeRatioTarget)
          << c.name << " meets issue 18's layer targets: set its targets_met";
    }
  }
  std::cout << fmt::format(
      "{}: shortest edge {:.4g} = {:.5f} x the median {:.4g}; boundary hexes' edge ratio max "
      "{:.2f}, p99 {:.2f}\n",
      c.name, edges.shortest, edges.shortest / edges.median, edges.median,
      edges.boundary_max_edge_ratio, edges.boundary_p99_edge_ratio);
  std::cout << fmt::format("{}: {} hexes, {} invalid, min scaled Jacobian {:.3f}, volume {:.4f}\n",
                           c.name, r.mesh.num_hexes(), invalid,
                           r.summary[HexMetric::scaled_jacobian].min,
                           volume / r.diagnosis.enclosed_volume);
}

// The table of docs/benchmarks.md ("Every shared surface, default pipeline
// and O-grid"; bench/mesh_table.py) as of 2026-12-21, before repair went
// regional: every row at most as many invalid hexes as then (none but in
// two forced axis-aligned O-grids), and a minimum scaled Jacobian no more
// than 0.05 under that table's.
INSTANTIATE_TEST_SUITE_P(
    Bones, DefaultPipeline,
    ::testing::Values(Case{.name = "phalanx",
                           .file = "phalanx_index_proximal.vtp",
                           .scale = 1000,
                           .ogrid = false,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.551},
                      Case{.name = "phalanx_ogrid",
                           .file = "phalanx_index_proximal.vtp",
                           .scale = 1000,
                           .ogrid = true,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.525},
                      Case{.name = "phalanx_axis_aligned",
                           .file = "phalanx_index_proximal.vtp",
                           .scale = 1000,
                           .ogrid = false,
                           .axis_aligned = true,
                           .max_invalid = 0,
                           .check_volume = true,
                           // 0.551 since the pre-layer seed rule (2026-12-22; -0.033 before).
                           .min_scaled_jacobian = 0.501},
                      Case{.name = "phalanx_ogrid_axis_aligned",
                           .file = "phalanx_index_proximal.vtp",
                           .scale = 1000,
                           .ogrid = true,
                           .axis_aligned = true,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = -0.008},
                      Case{.name = "lowres_open",
                           .file = "phalanx_index_proximal_lowres_open.vtp",
                           .scale = 1000,
                           .ogrid = false,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.262},
                      Case{.name = "lowres_open_ogrid",
                           .file = "phalanx_index_proximal_lowres_open.vtp",
                           .scale = 1000,
                           .ogrid = true,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.102},
                      Case{.name = "lowres_open_axis_aligned",
                           .file = "phalanx_index_proximal_lowres_open.vtp",
                           .scale = 1000,
                           .ogrid = false,
                           .axis_aligned = true,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.091},
                      Case{.name = "lowres_open_ogrid_axis_aligned",
                           .file = "phalanx_index_proximal_lowres_open.vtp",
                           .scale = 1000,
                           .ogrid = true,
                           .axis_aligned = true,
                           .max_invalid = 2,
                           .check_volume = true,
                           .min_scaled_jacobian = -0.077},
                      Case{.name = "lunate",
                           .file = "lunate.vtp",
                           .scale = 1000,
                           .ogrid = false,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.552},
                      Case{.name = "lunate_ogrid",
                           .file = "lunate.vtp",
                           .scale = 1000,
                           .ogrid = true,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.552},
                      Case{.name = "lunate_axis_aligned",
                           .file = "lunate.vtp",
                           .scale = 1000,
                           .ogrid = false,
                           .axis_aligned = true,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.55},
                      Case{.name = "lunate_ogrid_axis_aligned",
                           .file = "lunate.vtp",
                           .scale = 1000,
                           .ogrid = true,
                           .axis_aligned = true,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.531},
                      Case{.name = "femur",
                           .file = "femur_r.vtp",
                           .scale = 1000,
                           .ogrid = false,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.323},
                      Case{.name = "femur_ogrid",
                           .file = "femur_r.vtp",
                           .scale = 1000,
                           .ogrid = true,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = -0.05},
                      Case{.name = "femur_axis_aligned",
                           .file = "femur_r.vtp",
                           .scale = 1000,
                           .ogrid = false,
                           .axis_aligned = true,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.01},
                      Case{.name = "femur_ogrid_axis_aligned",
                           .file = "femur_r.vtp",
                           .scale = 1000,
                           .ogrid = true,
                           .axis_aligned = true,
                           .max_invalid = 3,
                           .check_volume = true,
                           .min_scaled_jacobian = -0.109},
                      Case{.name = "ct_femur",
                           .file = "ct_femur_right.stl",
                           .scale = 1,
                           .ogrid = false,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.087},
                      Case{.name = "ct_femur_ogrid",
                           .file = "ct_femur_right.stl",
                           .scale = 1,
                           .ogrid = true,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.378},
                      Case{.name = "ct_femur_axis_aligned",
                           .file = "ct_femur_right.stl",
                           .scale = 1,
                           .ogrid = false,
                           .axis_aligned = true,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = -0.015},
                      Case{.name = "ct_femur_ogrid_axis_aligned",
                           .file = "ct_femur_right.stl",
                           .scale = 1,
                           .ogrid = true,
                           .axis_aligned = true,
                           .max_invalid = 0,
                           .check_volume = true,
                           .min_scaled_jacobian = 0.081},
                      Case{.name = "iafemesh_surface2",
                           .file = "iafemesh_surface2.vtk",
                           .scale = 1,
                           .ogrid = false,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = false,
                           .min_scaled_jacobian = 0.07},
                      Case{.name = "iafemesh_surface2_ogrid",
                           .file = "iafemesh_surface2.vtk",
                           .scale = 1,
                           .ogrid = true,
                           .axis_aligned = false,
                           .max_invalid = 0,
                           .check_volume = false,
                           .min_scaled_jacobian = 0.055},
                      Case{.name = "iafemesh_surface2_axis_aligned",
                           .file = "iafemesh_surface2.vtk",
                           .scale = 1,
                           .ogrid = false,
                           .axis_aligned = true,
                           .max_invalid = 0,
                           .check_volume = false,
                           .min_scaled_jacobian = 0.07},
                      Case{.name = "iafemesh_surface2_ogrid_axis_aligned",
                           .file = "iafemesh_surface2.vtk",
                           .scale = 1,
                           .ogrid = true,
                           .axis_aligned = true,
                           .max_invalid = 0,
                           .check_volume = false,
                           .min_scaled_jacobian = 0.055},
                      // Valid through the fallback (its first pass leaves 6 invalid).
                      Case{.name = "lowres_open_old_defaults",
                           .file = "phalanx_index_proximal_lowres_open.vtp",
                           .scale = 1000,
                           .min_scaled_jacobian = 0.12,
                           .by_fallback = true,
                           .old_defaults = true}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace femesh

// The grid method (issue 17) on shapes of every genus: the generated torus,
// double torus, thin-walled ring and vertebra-like ring, and every shared
// surface (../shared/data/surfaces; skipped when absent), at the default
// element size, as `femesh mesh --method grid` runs them. Asserted: every hex
// valid (the 27 Bernstein coefficients of det J positive), the mesh
// boundary's Euler characteristic the surface's (computed here from the
// boundary faces, independently of the mesher's report), both distances
// between surface and mesh boundary within 1 % of the diagonal, the volume
// (the exact integral of det J) within 2 % of the enclosed one, the boundary
// layer's promise (every hex touching the surface has exactly one face on
// it), and that `auto` explains its choice.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <set>

#include "femesh/core/element_faces.hpp"
#include "femesh/mesh/manifold_voxels.hpp"
#include "femesh/mesh/mesh_block_structure.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/mesh/mesh_surface_grid.hpp"
#include "femesh/quality/check_hex_topology.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"
#include "femesh/surface/cap_holes.hpp"
#include "femesh/surface/read_surface.hpp"
#include "femesh/surface/sample_phalanx.hpp"
#include "femesh/surface/sample_shapes.hpp"
#include "support/boundary_distance.hpp"
#include "support/sanitized_run.hpp"

namespace femesh {
namespace {

const std::filesystem::path kData = FEMESH_SHARED_DATA;

// V - E + F of the boundary faces, counted here.
Index boundary_euler(const HexMesh& mesh) {
  std::set<Index> v;
  std::set<std::pair<Index, Index>> e;
  Index f = 0;
  for (const ElementFace& face : boundary_element_faces(mesh.hexes)) {
    ++f;
    const Hex& h = mesh.hexes[face.element];
    for (int c = 0; c < 4; ++c) {
      const Index a = h[kFaceCorners[face.face][c]], b = h[kFaceCorners[face.face][(c + 1) % 4]];
      v.insert(a);
      e.insert({std::min(a, b), std::max(a, b)});
    }
  }
  return static_cast<Index>(v.size()) - static_cast<Index>(e.size()) + f;
}

struct Shape {
  std::string name;
  std::function<TriangleSurface()> make;  // or empty: the shared file
  std::string file;
  double scale = 1;
  Index euler = 0;  // of the surface (checked for the generated ones)
  // The distances and the volume are checked; not for a surface cut open at
  // both ends (iafemesh_surface2: 2 holes of 559 edges), whose enclosed
  // volume is only approximate and whose caps are the mesher's own.
  bool faithful = true;
};
void PrintTo(const Shape& s, std::ostream* os) { *os << s.name; }

class GridMethod : public ::testing::TestWithParam<Shape> {};

// Under the sanitizers (support/sanitized_run.hpp): one shape per distinct
// code path (a closed genus-1 shape, an open surface capped), at a quarter of
// the default cells; every assertion below holds at any size. The thin wall's
// size is GridElementSize's (below), run there too; the thin ring and the
// surface cut open at both ends took 195 s and 205 s at a quarter.
const std::set<std::string> kSanitizedShapes = {"torus", "lowres_open"};

// The library's defaults, with a quarter of the cells under the sanitizers.
MeshSurfaceOptions options_for(MeshMethod method) {
  MeshSurfaceOptions options;
  options.method = method;
  if (test::sanitized_run()) options.seeds.default_num_hexes = test::kSanitizedDefaultNumHexes;
  return options;
}

TEST_P(GridMethod, ValidFaithfulAndKeepsTheTopology) {
  const Shape& s = GetParam();
  if (test::sanitized_run() && !kSanitizedShapes.contains(s.name))
    GTEST_SKIP() << "sanitized run: its code path is another shape's (kSanitizedShapes)";
  TriangleSurface surface;
  if (s.make) {
    surface = s.make();
  } else {
    const auto path = kData / "surfaces" / s.file;
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
    surface = read_surface(path, {.scale = s.scale}).surface;
  }
  const MeshSurfaceOptions options = options_for(MeshMethod::grid);
  PhaseLog log;
  const MeshSurfaceResult r = mesh_surface(surface, options, log);
  ASSERT_EQ(r.method, MeshMethod::grid);
  ASSERT_TRUE(r.grid.has_value());
  if (s.make) {
    EXPECT_TRUE(r.diagnosis.closed() && r.diagnosis.manifold()) << s.name;
    EXPECT_EQ(r.diagnosis.euler_characteristic, s.euler);
  }
  Index invalid = 0;
  double volume = 0;
  for (const Hex& h : r.mesh.hexes) {
    HexCorners x;
    for (int k = 0; k < 8; ++k) x[k] = r.mesh.nodes[h[k]];
    invalid += min_jacobian_bound(x) <= 0;
    volume += exact_hex_volume(x);
  }
  EXPECT_EQ(invalid, 0);
  EXPECT_EQ(invalid, r.summary.num_invalid);
  // The surface's with every hole capped (+1 per boundary loop).
  EXPECT_EQ(r.topology.surface_euler,
            r.diagnosis.euler_characteristic + r.diagnosis.num_boundary_loops);
  EXPECT_EQ(boundary_euler(r.mesh), r.topology.surface_euler);
  EXPECT_TRUE(r.topology.kept());
  const HexTopologyReport t = check_hex_topology(r.mesh);
  EXPECT_EQ(t.num_faces_shared_by_more_than_two, 0);
  EXPECT_TRUE(t.boundary_closed());
  ASSERT_TRUE(r.layer.inserted);
  std::vector<int> faces_on(r.mesh.hexes.size(), 0);
  std::vector<std::uint8_t> on_boundary(r.mesh.nodes.size(), 0);
  for (const ElementFace& f : boundary_element_faces(r.mesh.hexes)) {
    ++faces_on[f.element];
    for (int c : kFaceCorners[f.face]) on_boundary[r.mesh.hexes[f.element][c]] = 1;
  }
  for (Index h = 0; h < r.mesh.num_hexes(); ++h) {
    const bool touches = std::any_of(r.mesh.hexes[h].begin(), r.mesh.hexes[h].end(),
                                     [&](Index n) { return on_boundary[n] != 0; });
    ASSERT_EQ(faces_on[h], touches ? 1 : 0) << "hex " << h;
  }
  const double diag = surface.bounds().diagonal();
  // An open surface is meshed with its holes capped: the nodes lie on that.
  TriangleSurface capped = surface;
  EXPECT_EQ(cap_holes(capped), r.diagnosis.num_boundary_loops);
  EXPECT_EQ(r.grid->holes_capped, r.diagnosis.num_boundary_loops);
  EXPECT_LE(test::max_boundary_distance(r.mesh, capped), 1e-6 * diag);
  if (s.faithful) {
    EXPECT_LE(r.fidelity.surface_to_mesh_max, 0.01 * diag);
    EXPECT_LE(r.fidelity.mesh_to_surface_max, 0.01 * diag);
    EXPECT_NEAR(volume / r.diagnosis.enclosed_volume, 1.0, 0.02);
  }
  std::cout << fmt::format(
      "{}: {} hexes (h {:.3g}), {} invalid, min SJ {:.3f}, volume {:.4f}, chi {} -> {}, "
      "distances {:.3f} / {:.3f} % of the diagonal, {:.1f} s\n",
      s.name, r.mesh.num_hexes(), r.grid->element_size, invalid,
      r.summary[HexMetric::scaled_jacobian].min, volume / r.diagnosis.enclosed_volume,
      r.topology.surface_euler, r.topology.boundary_euler,
      100 * r.fidelity.surface_to_mesh_max / diag, 100 * r.fidelity.mesh_to_surface_max / diag,
      log.total_seconds());
}

INSTANTIATE_TEST_SUITE_P(
    Shapes, GridMethod,
    ::testing::Values(Shape{"torus", [] { return make_torus(); }, "", 1, 0},
                      Shape{"double_torus", [] { return make_double_torus(); }, "", 1, -2},
                      Shape{"thin_ring", [] { return make_thin_ring(); }, "", 1, 0},
                      Shape{"vertebra_like", [] { return make_vertebra_like(); }, "", 1, 0},
                      Shape{"phalanx", {}, "phalanx_index_proximal.vtp", 1000},
                      Shape{"lowres_open", {}, "phalanx_index_proximal_lowres_open.vtp", 1000},
                      Shape{"lunate", {}, "lunate.vtp", 1000},
                      Shape{"femur", {}, "femur_r.vtp", 1000},
                      Shape{"ct_femur", {}, "ct_femur_right.stl", 1},
                      Shape{"iafemesh_surface2", {}, "iafemesh_surface2.vtk", 1, 0, false}),
    [](const auto& info) { return info.param.name; });

// auto: a surface with a hole goes to the grid at once, and says why; a ball
// is meshed by the block if that mesh meets every target, and the reason
// names what the block's mesh lacked otherwise.
TEST(AutoMethod, ExplainsItsChoice) {
  PhaseLog log;
  const MeshSurfaceOptions options = options_for(MeshMethod::automatic);
  const MeshSurfaceResult torus = mesh_surface(make_torus(), options, log);
  EXPECT_EQ(torus.method, MeshMethod::grid);
  EXPECT_NE(torus.method_reason.find("Euler characteristic is 0"), std::string::npos)
      << torus.method_reason;
  EXPECT_TRUE(torus.acceptable());

  TriangleSurface phalanx;
  {
    // The sample phalanx: genus 0.
    const auto path = kData / "surfaces" / "phalanx_index_proximal.vtp";
    if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
    phalanx = read_surface(path, {.scale = 1000}).surface;
  }
  const MeshSurfaceResult r = mesh_surface(phalanx, options, log);
  if (r.method == MeshMethod::block) {
    EXPECT_NE(r.method_reason.find("is valid, keeps the topology"), std::string::npos);
    EXPECT_EQ(r.summary.num_invalid, 0);
    EXPECT_TRUE(r.topology.kept());
    EXPECT_LE(r.fidelity.worst_relative(), 0.01);
  } else {
    EXPECT_EQ(r.method, MeshMethod::grid);
    EXPECT_NE(r.method_reason.find("the block mesh had"), std::string::npos) << r.method_reason;
  }
}

// auto on a ball whose projected block already lies off the surface beyond
// auto's tolerance (the lunate: 1.64 % of the diagonal) goes to the grid
// before any repair of the block: no block stage after the check runs.
TEST(AutoMethod, AbandonsABlockThatLiesOffTheSurfaceBeforeRepair) {
  if (test::sanitized_run())
    GTEST_SKIP() << "sanitized run: MeshBlockStructure.AbandonsBeyondItsDistance covers the path";
  const auto path = kData / "surfaces" / "lunate.vtp";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  const TriangleSurface lunate = read_surface(path, {.scale = 1000}).surface;
  PhaseLog log;
  const MeshSurfaceResult r = mesh_surface(lunate, options_for(MeshMethod::automatic), log);
  EXPECT_EQ(r.method, MeshMethod::grid);
  EXPECT_NE(r.method_reason.find("before repair"), std::string::npos) << r.method_reason;
  EXPECT_TRUE(r.acceptable());
  EXPECT_LE(r.fidelity.worst_relative(), 0.01);
  const auto& phases = log.phases();
  const auto check = std::find_if(phases.begin(), phases.end(), [](const PhaseTime& p) {
    return p.name == "fidelity, projected";
  });
  ASSERT_NE(check, phases.end());
  // Between it and the grid's hexes: the abandoned mesh's quality (its
  // report) and the grid's sizing, no repair of the block.
  const auto grid_hexes =
      std::find_if(check, phases.end(), [](const PhaseTime& p) { return p.name == "grid hexes"; });
  ASSERT_NE(grid_hexes, phases.end());
  for (auto p = check + 1; p != grid_hexes; ++p) {
    EXPECT_TRUE(p->name == "quality" || p->name == "thinnest part" || p->name == "element size" ||
                p->name == "cells inside" || p->name == "manifold cells")
        << "a block stage ran after the block was abandoned: " << p->name;
  }
  EXPECT_EQ(std::count_if(phases.begin(), phases.end(),
                          [](const PhaseTime& p) { return p.name == "trilinear nodes"; }),
            1);
}

// Divisions given to auto are a resolution: the block keeps them where its
// projection lies on the surface (the phalanx); where the block is abandoned
// (the lunate) or cannot keep the genus (the torus), the grid gets as many
// cells in the surface's volume as the divisions give the block.
TEST(AutoMethod, DivisionsAreTheBlocksOrTheGridsResolution) {
  if (test::sanitized_run())
    GTEST_SKIP() << "sanitized run: MeshBlockStructure.AbandonsBeyondItsDistance covers the path";
  MeshSurfaceOptions options = options_for(MeshMethod::automatic);
  options.seeds.divisions = Divisions{12, 12, 12};
  PhaseLog log;
  const TriangleSurface torus = make_torus();
  const MeshSurfaceResult ring = mesh_surface(torus, options, log);
  EXPECT_EQ(ring.method, MeshMethod::grid);
  EXPECT_TRUE(ring.acceptable());
  ASSERT_TRUE(ring.grid.has_value());
  EXPECT_NE(ring.grid->size_reason.find("divisions 12x12x12"), std::string::npos)
      << ring.grid->size_reason;
  // The grid's cells inside: 12^3 in the torus's volume, within what the
  // cells along its surface add or leave out.
  EXPECT_GT(ring.grid->cells_inside, 0.7 * 1728);
  EXPECT_LT(ring.grid->cells_inside, 1.4 * 1728);

  // The sample phalanx at 6 x 6 x 20: the block lies 4.6 % off, the grid at
  // 720 cells further still: the block the divisions were given for stands.
  options.seeds.divisions = Divisions{6, 6, 20};
  const MeshSurfaceResult coarse = mesh_surface(make_sample_phalanx(), options, log);
  EXPECT_EQ(coarse.method, MeshMethod::block);
  EXPECT_NE(coarse.method_reason.find("the grid at their resolution had"), std::string::npos)
      << coarse.method_reason;
  EXPECT_EQ(coarse.summary.num_invalid, 0);

  const auto lunate_path = kData / "surfaces" / "lunate.vtp";
  const auto phalanx_path = kData / "surfaces" / "phalanx_index_proximal.vtp";
  if (!std::filesystem::exists(lunate_path) || !std::filesystem::exists(phalanx_path))
    GTEST_SKIP() << "shared data absent: " << lunate_path;
  options.seeds.divisions = Divisions{26, 26, 26};
  const MeshSurfaceResult lunate =
      mesh_surface(read_surface(lunate_path, {.scale = 1000}).surface, options, log);
  EXPECT_EQ(lunate.method, MeshMethod::grid);
  EXPECT_NE(lunate.method_reason.find("as many cells as the divisions give the block"),
            std::string::npos)
      << lunate.method_reason;
  EXPECT_TRUE(lunate.acceptable());
  EXPECT_LE(lunate.fidelity.worst_relative(), 0.01);
  ASSERT_TRUE(lunate.grid.has_value());
  EXPECT_GT(lunate.grid->cells_inside, 0.7 * 26 * 26 * 26);
  EXPECT_LT(lunate.grid->cells_inside, 1.4 * 26 * 26 * 26);

  options.seeds.divisions = Divisions{8, 30, 11};
  const MeshSurfaceResult phalanx =
      mesh_surface(read_surface(phalanx_path, {.scale = 1000}).surface, options, log);
  EXPECT_EQ(phalanx.method, MeshMethod::block);
  EXPECT_EQ(phalanx.method_reason, "divisions of the block were given");
  EXPECT_EQ(phalanx.divisions, (Divisions{8, 30, 11}));
}

// MeshingOptions::abandon_beyond on one block of the phalanx (projected: about
// 0.45 % of the diagonal from the surface): below that distance the mesh is
// returned as projected, with no layer and no repair; above it the pipeline
// runs whole.
TEST(MeshBlockStructure, AbandonsBeyondItsDistance) {
  const auto path = kData / "surfaces" / "phalanx_index_proximal.vtp";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  const TriangleSurface phalanx = read_surface(path, {.scale = 1000}).surface;
  const ClosestPointIndex index(phalanx);
  const SurfaceConstraint constraint{phalanx, index};
  const BlockStructure structure = one_block_structure(fit_block(phalanx, {}), {6, 20, 8});
  MeshingOptions options;
  options.abandon_beyond = 1e-4;
  PhaseLog log;
  const MeshingResult abandoned = mesh_block_structure(structure, &constraint, options, log);
  ASSERT_TRUE(abandoned.abandoned_at.has_value());
  EXPECT_GT(*abandoned.abandoned_at, 1e-4);
  EXPECT_LT(*abandoned.abandoned_at, 0.05);
  EXPECT_EQ(abandoned.mesh.num_hexes(), 6 * 20 * 8) << "no boundary layer";
  for (const PhaseTime& p : log.phases()) {
    EXPECT_NE(p.name, "untangle");
    EXPECT_NE(p.name, "optimize");
  }
  options.abandon_beyond = 0.5;
  const MeshingResult whole = mesh_block_structure(structure, &constraint, options, log);
  EXPECT_FALSE(whole.abandoned_at.has_value());
  EXPECT_GT(whole.mesh.num_hexes(), 6 * 20 * 8) << "the boundary layer";
  EXPECT_EQ(whole.summary.num_invalid, 0);
}

// The block's topology on a torus is a ball's: forced, it is reported as not kept.
TEST(BlockMethod, ReportsTheLostHoleOfATorus) {
  PhaseLog log;
  MeshSurfaceOptions options = options_for(MeshMethod::block);
  // The optimizer works long on this mesh, which no repair makes valid: under
  // the sanitizers a coarse one (the hole is lost at any size).
  if (test::sanitized_run()) options.seeds.default_num_hexes = 512;
  const MeshSurfaceResult r = mesh_surface(make_torus(), options, log);
  EXPECT_EQ(r.topology.surface_euler, 0);
  EXPECT_EQ(r.topology.boundary_euler, 2);
  EXPECT_FALSE(r.topology.kept());
  EXPECT_FALSE(r.acceptable());
}

// Voxel sets whose boundary is not a manifold are mended by adding cells.
TEST(ManifoldVoxels, MendsEdgeVertexAndNeckDefects) {
  const std::array<Index, 3> n{8, 8, 8};
  auto cell = [&](Index i, Index j, Index k) { return size_t(i + 8 * (j + 8 * k)); };
  auto closeness = [](std::int64_t c) { return double(c % 7); };
  {
    std::vector<std::uint8_t> keep(512, 0);
    keep[cell(3, 3, 3)] = keep[cell(4, 4, 3)] = 1;  // sharing only an edge
    keep[cell(3, 3, 4)] = keep[cell(4, 4, 4)] = 1;
    EXPECT_GT(count_voxel_defects(n, keep), 0);
    const VoxelRepairReport r = make_voxels_manifold(n, keep, closeness);
    EXPECT_GT(r.edge_defects, 0);
    EXPECT_EQ(r.left, 0);
    EXPECT_EQ(count_voxel_defects(n, keep), 0);
  }
  {
    std::vector<std::uint8_t> keep(512, 0);
    for (Index i = 2; i < 4; ++i)
      for (Index j = 2; j < 4; ++j)
        for (Index k = 2; k < 4; ++k) keep[cell(i, j, k)] = keep[cell(i + 2, j + 2, k + 2)] = 1;
    // Two 2x2x2 cubes meeting at one vertex.
    EXPECT_GT(count_voxel_defects(n, keep), 0);
    const VoxelRepairReport r = make_voxels_manifold(n, keep, closeness);
    EXPECT_GT(r.vertex_defects, 0);
    EXPECT_EQ(count_voxel_defects(n, keep), 0);
  }
  {
    std::vector<std::uint8_t> keep(512, 0);
    for (Index i = 2; i < 6; ++i) keep[cell(i, 3, 3)] = 1;  // a rod one cell thick
    const VoxelRepairReport r = make_voxels_manifold(n, keep, closeness);
    EXPECT_GT(r.thin_defects, 0);
    EXPECT_EQ(count_voxel_defects(n, keep), 0);
  }
}

}  // namespace
}  // namespace femesh

namespace femesh {
namespace {

// The default size gives the thinnest part 2 elements across however thin it
// is (no floor tied to the default count), unless --max-elements forbids it,
// and then says so.
TEST(GridElementSize, ThinnestPartTwoAcrossWithinTheElementLimit) {
  // A 0.4 mm wall on a ring of 20 mm: the 8000-cell size would be about 0.6.
  const TriangleSurface ring = make_thin_ring(20.0, 0.4, 20.0, 160);
  GridMeshOptions options;
  Thinness thin;
  std::string reason;
  const double h = default_grid_element_size(ring, options, thin, reason);
  // The rays from the profile's rounded corners cut across them: the measure
  // is at most the wall, and not far under it.
  EXPECT_LE(thin.thickness, 0.4 * 1.05);
  EXPECT_GE(thin.thickness, 0.4 * 0.35);
  EXPECT_LE(h, thin.thinnest() / 2 * (1 + 1e-12)) << reason;
  EXPECT_NE(reason.find("thinnest part"), std::string::npos) << reason;
  // Where it is: in the wall (radius 20 +- 0.2, |z| <= 10).
  const Vec3 at = thin.thinnest_at();
  EXPECT_NEAR(std::hypot(at[0], at[1]), 20.0, 0.3) << at.transpose();
  EXPECT_LE(std::abs(at[2]), 10.0);

  options.max_hexes = 20000;
  std::string limited;
  const double coarse = default_grid_element_size(ring, options, thin, limited);
  EXPECT_GT(coarse, h);
  EXPECT_NE(limited.find("--max-elements"), std::string::npos) << limited;
}

// A given size too coarse for the wall: the mesh is made, and the report and
// the warning say the thinnest part is under 2 elements across, and where.
TEST(GridElementSize, ReportsWhereAGivenSizeLeavesAPartUnresolved) {
  const TriangleSurface ring = make_thin_ring();  // 2.5 mm wall
  PhaseLog log;
  MeshSurfaceOptions options;
  options.method = MeshMethod::grid;
  options.grid_element_size = 1.6;
  const MeshSurfaceResult r = mesh_surface(ring, options, log);
  ASSERT_TRUE(r.grid);
  EXPECT_LE(r.grid->thinness.thinnest(), 2.5 * 1.05);
  EXPECT_GE(r.grid->thinness.thinnest(), 2.5 * 0.7);
  EXPECT_FALSE(r.grid->thin_part_resolved());
  EXPECT_LT(r.grid->elements_across_thinnest(), 2.0);
  const Vec3 at = r.grid->thinness.thinnest_at();
  EXPECT_NEAR(std::hypot(at[0], at[1]), 20.0, 1.3) << at.transpose();
  bool warned = false;
  for (const std::string& w : r.warnings)
    warned = warned || (w.find("under 2") != std::string::npos &&
                        w.find(fmt::format("--element-size {:.3g}",
                                           r.grid->thinness.thinnest() / 2)) != std::string::npos);
  EXPECT_TRUE(warned) << fmt::format("{}", fmt::join(r.warnings, "\n"));
}

}  // namespace
}  // namespace femesh

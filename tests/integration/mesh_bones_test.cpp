// Integration: the whole single-block job on real bones from ../shared/data.
// Properties that can fail: every corner Jacobian positive, a conforming mesh
// with a closed boundary, boundary nodes on the surface (checked by brute
// force, independently of the closest-point index), volume matching.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <filesystem>

#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/quality/check_hex_topology.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"
#include "femesh/surface/closest_point_on_triangle.hpp"
#include "femesh/surface/read_surface.hpp"
#include "support/boundary_distance.hpp"

namespace femesh {
namespace {

const std::filesystem::path kData = FEMESH_SHARED_DATA;

struct BoneCase {
  std::string file;
  double scale;
  double element_size;  // mm
  bool ogrid = false;   // the block as an O-grid (a core and a layer of 6 blocks)
};

void PrintTo(const BoneCase& c, std::ostream* os) {
  *os << c.file << " at " << c.element_size << " mm" << (c.ogrid ? " as an O-grid" : "");
}

class MeshBone : public ::testing::TestWithParam<BoneCase> {};

TEST_P(MeshBone, IsValidConformingAndOnTheSurface) {
  const auto path = kData / "surfaces" / GetParam().file;
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  const LoadedSurface loaded = read_surface(path, {.scale = GetParam().scale});
  PhaseLog log;
  MeshSurfaceOptions options;
  options.block.alignment = BlockAlignment::principal;
  options.seeds.element_size = GetParam().element_size;
  if (GetParam().ogrid) options.ogrid = OGrid{};
  const MeshSurfaceResult r = mesh_surface(loaded.surface, options, log);
  // Every hex proven valid everywhere (27 Bernstein coefficients), not only at corners.
  EXPECT_EQ(r.summary.num_invalid, 0);
  for (Index h = 0; h < r.mesh.num_hexes(); ++h) {
    ASSERT_GT(r.quality.min_jacobian_bound[h], 0) << "hex " << h;
  }
  if (GetParam().ogrid) EXPECT_EQ(r.exterior_faces.size(), 6u);  // the layer's outer faces
  ASSERT_TRUE(r.diagnosis.closed());
  ASSERT_GT(r.mesh.num_hexes(), 500);

  // Every element positive at all 8 corners.
  EXPECT_EQ(r.summary.num_nonpositive_jacobian, 0);
  for (Index h = 0; h < r.mesh.num_hexes(); ++h) {
    ASSERT_GT(r.quality.min_corner_det[h], 0) << "hex " << h;
  }
  // Conforming, closed boundary.
  const HexTopologyReport t = check_hex_topology(r.mesh);
  EXPECT_EQ(t.num_faces_shared_by_more_than_two, 0);
  EXPECT_TRUE(t.boundary_closed());
  // Boundary nodes on the surface.
  const double diag = loaded.surface.bounds().diagonal();
  EXPECT_LE(test::max_boundary_distance(r.mesh, loaded.surface), 1e-6 * diag);
  // Volume of the mesh within 3 % of the enclosed volume.
  double volume = 0;  // exact (the integral of det J), not Verdict's hex volume
  for (const Hex& h : r.mesh.hexes) {
    HexCorners x;
    for (int c = 0; c < 8; ++c) x[c] = r.mesh.nodes[h[c]];
    volume += exact_hex_volume(x);
  }
  EXPECT_NEAR(volume / r.diagnosis.enclosed_volume, 1.0, 0.03);
  std::cout << fmt::format(
      "{}: {} hexes, min scaled Jacobian {:.3f}, mean {:.3f}, volume ratio {:.4f}\n",
      GetParam().file, r.mesh.num_hexes(), r.summary[HexMetric::scaled_jacobian].min,
      r.summary[HexMetric::scaled_jacobian].mean, volume / r.diagnosis.enclosed_volume);
}

INSTANTIATE_TEST_SUITE_P(
    Bones, MeshBone,
    ::testing::Values(BoneCase{"phalanx_index_proximal.vtp", 1000.0, 1.0},
                      BoneCase{"phalanx_index_proximal.vtp", 1000.0, 1.5},
                      BoneCase{"lunate.vtp", 1000.0, 1.0}, BoneCase{"lunate.vtp", 1000.0, 1.5},
                      BoneCase{"phalanx_index_proximal.vtp", 1000.0, 1.0, true},
                      BoneCase{"lunate.vtp", 1000.0, 1.0, true}),
    [](const auto& info) {
      return std::filesystem::path(info.param.file).stem().string() + "_h" +
             std::to_string(static_cast<int>(info.param.element_size * 10)) +
             (info.param.ogrid ? "_ogrid" : "");
    });

// The whole femur with its head and neck is a hard shape for one block: the
// figures are reported, and validity is left to the optimization / O-grid work.
TEST(MeshFemur, MeshesAndReportsItsFigures) {
  const auto path = kData / "surfaces" / "femur_r.vtp";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  const LoadedSurface loaded = read_surface(path, {.scale = 1000.0});
  PhaseLog log;
  const MeshSurfaceResult r = mesh_surface(loaded.surface, {}, log);
  const HexTopologyReport t = check_hex_topology(r.mesh);
  EXPECT_TRUE(t.boundary_closed());
  EXPECT_LE(test::max_boundary_distance(r.mesh, loaded.surface),
            1e-6 * loaded.surface.bounds().diagonal());
  std::cout << fmt::format("femur_r: {} hexes, {} invalid, min scaled Jacobian {:.3f}\n",
                           r.mesh.num_hexes(), r.summary.num_nonpositive_jacobian,
                           r.summary[HexMetric::scaled_jacobian].min);
  RecordProperty("invalid_elements", r.summary.num_nonpositive_jacobian);
}

}  // namespace
}  // namespace femesh

// Integration: conforming multiblock meshes of block structures.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "femesh/blocks/apply_edit.hpp"
#include "femesh/blocks/edge_chains.hpp"
#include "femesh/blocks/fit_block.hpp"
#include "femesh/io/iafemesh_blocks.hpp"
#include "femesh/mesh/generate_multiblock_mesh.hpp"
#include "femesh/mesh/untangle_hexes.hpp"
#include "femesh/quality/check_hex_topology.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "femesh/surface/read_surface.hpp"

namespace femesh {
namespace {

const std::filesystem::path kData = FEMESH_SHARED_DATA;

// No two nodes at the same place: numbering by topology, not by merging.
Index num_coincident_nodes(const HexMesh& m, double tol) {
  std::vector<Index> order(m.nodes.size());
  for (Index n = 0; n < m.num_nodes(); ++n) order[n] = n;
  std::sort(order.begin(), order.end(),
            [&](Index a, Index b) { return m.nodes[a].x() < m.nodes[b].x(); });
  Index count = 0;
  for (size_t a = 0; a < order.size(); ++a)
    for (size_t b = a + 1; b < order.size() && m.nodes[order[b]].x() - m.nodes[order[a]].x() <= tol;
         ++b)
      if ((m.nodes[order[a]] - m.nodes[order[b]]).norm() <= tol) ++count;
  return count;
}

class MultiblockIaFemesh : public ::testing::TestWithParam<std::string> {};

TEST_P(MultiblockIaFemesh, TwentyEightBlocksMeshConformingly) {
  const auto path = kData / "blocks" / GetParam();
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  const BlockStructure s = read_iafemesh_blocks(path);
  PhaseLog log;
  const MultiblockMesh mb = generate_multiblock_mesh(s, nullptr, {}, log);
  EXPECT_EQ(mb.mesh.num_hexes(), num_hexes(s));
  EXPECT_EQ(mb.mesh.num_hexes(), 13024);
  const HexTopologyReport t = check_hex_topology(mb.mesh);
  EXPECT_EQ(t.num_faces_shared_by_more_than_two, 0);
  EXPECT_TRUE(t.boundary_closed());
  EXPECT_EQ(t.num_unused_nodes, 0);
  EXPECT_EQ(num_coincident_nodes(mb.mesh, 1e-9 * 100), 0);
  // Every exterior block face is on the mesh boundary: as many boundary quads.
  size_t exterior_quads = 0;
  for (const auto& f : mb.exterior_faces) exterior_quads += f.hexes.size();
  EXPECT_EQ(static_cast<Index>(exterior_quads), t.num_boundary_faces);
}

INSTANTIATE_TEST_SUITE_P(Files, MultiblockIaFemesh,
                         ::testing::Values("iafemesh_1P_4Box.vtk", "iafemesh_bbox2_modified.vtk"),
                         [](const auto& info) {
                           return std::filesystem::path(info.param).stem().string();
                         });

TEST(MultiblockMesh, PhalanxInThreeStackedBlocksIsValidAndOnTheSurface) {
  const auto path = kData / "surfaces" / "phalanx_index_proximal.vtp";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  const LoadedSurface loaded = read_surface(path, {.scale = 1000.0});
  const FittedBlock fitted = fit_block(loaded.surface, {.alignment = BlockAlignment::principal});
  // One block around the bone, split twice along its long axis.
  BlockStructure s;
  Block b;
  for (int c = 0; c < 8; ++c) b.vertices[c] = s.add_vertex({fitted.corners[c], false});
  const BlockId first = s.add_block(b);
  int long_axis = 0;
  for (int a = 1; a < 3; ++a)
    if (fitted.extent[a] > fitted.extent[long_axis]) long_axis = a;
  s = apply(s, SplitBlock{first, long_axis, std::nullopt, 1.0 / 3.0});
  s = apply(s, SetDivisions{AllChains{}, std::nullopt, 1.0});  // 1 mm on every chain
  BlockId biggest{};
  double biggest_extent = 0;
  for (BlockId id : s.block_ids()) {
    const auto c = s.corners(id);
    const double len = (c[hex::kEdges[4 * long_axis][1]] - c[hex::kEdges[4 * long_axis][0]]).norm();
    if (len > biggest_extent) biggest_extent = len, biggest = id;
  }
  s = apply(s, SplitBlock{biggest, long_axis, std::nullopt, 0.5});
  ASSERT_EQ(s.num_blocks(), 3);

  const ClosestPointIndex index(loaded.surface);
  const SurfaceConstraint surface{loaded.surface, index};
  PhaseLog log;
  MultiblockMesh mb = generate_multiblock_mesh(s, &surface, {}, log);
  const UntangleReport u = untangle_hexes(mb.mesh, &surface);
  const QualitySummary q = summarize_quality(compute_hex_quality(mb.mesh.nodes, mb.mesh.hexes));
  std::cout << fmt::format(
      "phalanx, 3 blocks: {} hexes, {} folded before untangling, {} invalid, min SJ {:.3f}\n",
      mb.mesh.num_hexes(), u.num_inverted_before, q.num_nonpositive_jacobian,
      q[HexMetric::scaled_jacobian].min);
  EXPECT_EQ(q.num_nonpositive_jacobian, 0);
  const HexTopologyReport t = check_hex_topology(mb.mesh);
  EXPECT_EQ(t.num_faces_shared_by_more_than_two, 0);
  EXPECT_TRUE(t.boundary_closed());
  double worst = 0;
  for (Index n = 0; n < mb.mesh.num_nodes(); ++n)
    if (mb.mesh.node_on_surface[n])
      worst = std::max(worst, std::sqrt(index.closest(mb.mesh.nodes[n]).distance_squared));
  EXPECT_LE(worst, 1e-6 * loaded.surface.bounds().diagonal());
}

}  // namespace
}  // namespace femesh

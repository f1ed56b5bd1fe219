// Graded seeds in the multiblock mesher: element lengths along a graded chain
// form a geometric series with the requested first / last ratio, in every
// block of the chain, and the mesh stays conforming.
#include <gtest/gtest.h>

#include "femesh/blocks/apply_edit.hpp"
#include "femesh/mesh/fill_transfinite.hpp"
#include "femesh/mesh/generate_multiblock_mesh.hpp"
#include "femesh/quality/check_hex_topology.hpp"

namespace femesh {
namespace {

TEST(MeshGrading, GradedParametersAreAGeometricSeries) {
  const auto t = graded_parameters(5, 4.0);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_EQ(t.back(), 1.0);
  EXPECT_NEAR((t[1] - t[0]) / (t[5] - t[4]), 4.0, 1e-12);
  const double q = (t[2] - t[1]) / (t[1] - t[0]);
  for (int k = 1; k < 5; ++k) EXPECT_NEAR((t[k + 1] - t[k]) / (t[k] - t[k - 1]), q, 1e-12);
  const auto u = graded_parameters(4, 1.0);
  for (int k = 0; k <= 4; ++k) EXPECT_DOUBLE_EQ(u[k], k / 4.0);
}

TEST(MeshGrading, TwoGradedBlocksMeshConformingly) {
  // Two unit cubes side by side along x, then graded 3:1 along z.
  BlockStructure s;
  std::vector<VertexId> v;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) v.push_back(s.add_vertex({Vec3(i, j, k), false}));
  auto id = [&](int i, int j, int k) { return v[i + 3 * (j + 2 * k)]; };
  for (int b = 0; b < 2; ++b) {
    Block blk;
    for (int c = 0; c < 8; ++c) {
      const auto& uvw = hex::kCornerUvw[c];
      blk.vertices[c] = id(b + uvw[0], uvw[1], uvw[2]);
    }
    s.add_block(blk);
  }
  s = apply(s, SetDivisions{AllChains{}, 6, std::nullopt});
  s = apply(s, SetGrading{BlockAxisChainRef{BlockId{0}, 2}, 3.0});
  PhaseLog log;
  const MultiblockMesh mb = generate_multiblock_mesh(s, nullptr, {}, log);
  EXPECT_EQ(mb.mesh.num_hexes(), 2 * 6 * 6 * 6);
  const HexTopologyReport t = check_hex_topology(mb.mesh);
  EXPECT_EQ(t.num_faces_shared_by_more_than_two, 0);
  EXPECT_TRUE(t.boundary_closed());
  // Along z, in both blocks: first / last element height 3 (or 1/3 if the
  // chain runs from the top), the same in both blocks.
  std::array<double, 2> ratio{};
  for (int b = 0; b < 2; ++b) {
    double first = 0, last = 0;
    for (Index h = 0; h < mb.mesh.num_hexes(); ++h) {
      if (mb.mesh.hex_block[h] != b || mb.mesh.hex_ijk[h][0] != 0 || mb.mesh.hex_ijk[h][1] != 0)
        continue;
      const Hex& hx = mb.mesh.hexes[h];
      const double height = (mb.mesh.nodes[hx[4]] - mb.mesh.nodes[hx[0]]).norm();
      if (mb.mesh.hex_ijk[h][2] == 0) first = height;
      if (mb.mesh.hex_ijk[h][2] == 5) last = height;
    }
    ratio[b] = first / last;
  }
  EXPECT_NEAR(std::max(ratio[0], 1 / ratio[0]), 3.0, 1e-9);
  EXPECT_NEAR(ratio[0], ratio[1], 1e-9);
}

}  // namespace
}  // namespace femesh

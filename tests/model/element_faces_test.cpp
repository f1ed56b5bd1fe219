// Tests of the Abaqus face table and of boundary_element_faces.
#include "femesh/core/element_faces.hpp"

#include <gtest/gtest.h>

#include "femesh/mesh/quadratic_hexes.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

// Outward normal of face f of the unit cube from its corner order.
Vec3 face_normal(const HexMesh& m, const Hex& h, int f) {
  const auto& c = kFaceCorners[static_cast<size_t>(f)];
  const Vec3 a = m.nodes[h[c[0]]], b = m.nodes[h[c[1]]], d = m.nodes[h[c[3]]];
  return (b - a).cross(d - a);
}

TEST(ElementFaces, FaceCornersPointOutwardAndMatchAbaqusLabels) {
  const HexMesh m = test::structured_hex_grid(1, 1, 1);
  const Hex& h = m.hexes[0];
  // S1 bottom (-z), S2 top (+z), S3 y=0 (-y), S4 x=1 (+x), S5 y=1 (+y), S6 x=0 (-x).
  const std::array<Vec3, 6> expected = {Vec3(0, 0, -1), Vec3(0, 0, 1), Vec3(0, -1, 0),
                                        Vec3(1, 0, 0),  Vec3(0, 1, 0), Vec3(-1, 0, 0)};
  for (int f = 0; f < 6; ++f) {
    EXPECT_TRUE(face_normal(m, h, f).normalized().isApprox(expected[static_cast<size_t>(f)]))
        << "S" << f + 1;
  }
  // Abaqus prints S1 = 1-2-3-4: the reverse cycle of ours.
  EXPECT_EQ(kFaceCorners[0], (std::array<int, 4>{0, 3, 2, 1}));
}

TEST(ElementFaces, MidEdgesSitBetweenConsecutiveCorners) {
  // C3D20 mid-edge node 8 + e lies on edge e of the C3D20 edge order.
  const auto& edges = kHexEdgeCorners;
  for (size_t f = 0; f < 6; ++f) {
    for (size_t i = 0; i < 4; ++i) {
      const int a = kFaceCorners[f][i], b = kFaceCorners[f][(i + 1) % 4];
      const auto& e = edges[static_cast<size_t>(kFaceMidEdges[f][i] - 8)];
      EXPECT_TRUE((e[0] == a && e[1] == b) || (e[0] == b && e[1] == a))
          << "face S" << f + 1 << " position " << i;
    }
  }
}

TEST(ElementFaces, BoundaryOfAGridIsItsSkin) {
  const HexMesh m = test::structured_hex_grid(3, 2, 4);
  const std::vector<ElementFace> faces = boundary_element_faces(m.hexes, 100);
  EXPECT_EQ(faces.size(), 2u * (3 * 2 + 2 * 4 + 3 * 4));
  for (const ElementFace& f : faces) {
    ASSERT_GE(f.element, 100);
    const Hex& h = m.hexes[static_cast<size_t>(f.element - 100)];
    // Every boundary face's outward normal points out of the grid's box.
    Vec3 c = Vec3::Zero();
    for (int i : kFaceCorners[f.face]) c += m.nodes[h[i]] / 4;
    const Vec3 n = face_normal(m, h, f.face).normalized();
    const Vec3 centre(1.5, 1.0, 2.0);
    EXPECT_GT(n.dot(c - centre), 0.0);
    const bool on_skin =
        c.x() == 0 || c.x() == 3 || c.y() == 0 || c.y() == 2 || c.z() == 0 || c.z() == 4;
    EXPECT_TRUE(on_skin);
  }
  EXPECT_TRUE(std::is_sorted(faces.begin(), faces.end(), [](const auto& a, const auto& b) {
    return a.element != b.element ? a.element < b.element : a.face < b.face;
  }));
}

}  // namespace
}  // namespace femesh

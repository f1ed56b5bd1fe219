// Tests of write_surface_mesh: the exterior of a part, outward (the enclosed
// volume by the divergence theorem is the part's), as S4 / S3 shells, STL, VTP.
#include "femesh/io/write_surface_mesh.hpp"

#include <gtest/gtest.h>

#include "femesh/core/error.hpp"
#include "femesh/surface/read_surface.hpp"
#include "io_test_support.hpp"
#include "model_test_support.hpp"

namespace femesh {
namespace {

double enclosed_volume(const std::vector<Vec3>& p, const std::vector<std::array<Index, 3>>& t) {
  double v = 0;
  for (const auto& f : t) v += p[f[0]].dot(p[f[1]].cross(p[f[2]])) / 6;
  return v;
}

TEST(IoWriteSurfaceMesh, ExteriorIsClosedAndOutward) {
  const FeModel m = test::two_part_model();
  const PartExterior quads = part_exterior(m, 0, SurfaceElementShape::quads);
  EXPECT_EQ(quads.quads.size(), 32u);        // 2 (3*2 + 3*2 + 2*2)
  EXPECT_EQ(quads.points.size(), 36u - 2u);  // all but the 2 interior nodes
  const PartExterior tris = part_exterior(m, 1, SurfaceElementShape::triangles);
  EXPECT_EQ(tris.triangles.size(), 48u);
  EXPECT_NEAR(enclosed_volume(tris.points, tris.triangles), 8.0, 1e-12);
  for (Index n : tris.point_node) EXPECT_GE(n, m.parts[1].first_node);
}

TEST(IoWriteSurfaceMesh, ShorterDiagonalSplitsTheQuad) {
  FeModel m;
  HexMesh h = test::structured_hex_grid(1, 1, 1);
  const Index c4 = h.hexes[0][4], c6 = h.hexes[0][6];
  h.nodes[c6] += Vec3(0.5, 0.5, 0);  // the top face's diagonal 4-6 gets longer
  add_part(m, h, {.name = "p"});
  const PartExterior s = part_exterior(m, 0, SurfaceElementShape::triangles);
  // Top face S2 = 4-5-6-7: split along 5-7, so no triangle holds both 4 and 6.
  for (const auto& t : s.triangles) {
    int hits = 0;
    for (Index i : t) hits += (s.point_node[i] == c4 || s.point_node[i] == c6) ? 1 : 0;
    EXPECT_LT(hits, 2);
  }
}

TEST(IoWriteSurfaceMesh, WritesShellsStlAndVtp) {
  test::TempDir dir;
  const FeModel m = test::two_part_model();
  write_surface_mesh(dir / "s4.inp", m, 0);
  write_surface_mesh(dir / "s3.inp", m, 0, SurfaceElementShape::triangles);
  write_surface_mesh(dir / "s.stl", m, 1);
  write_surface_mesh(dir / "s.vtp", m, 0);
  const std::string s4 = test::read_text(dir / "s4.inp");
  EXPECT_NE(s4.find("*ELEMENT, TYPE=S4, ELSET=left_shell\n"), std::string::npos);
  EXPECT_NE(test::read_text(dir / "s3.inp").find("*ELEMENT, TYPE=S3, ELSET=left_shell\n"),
            std::string::npos);
  const LoadedSurface stl = read_surface(dir / "s.stl");
  EXPECT_EQ(stl.surface.num_triangles(), 48);
  EXPECT_NEAR(enclosed_volume(stl.surface.points, stl.surface.triangles), 8.0, 1e-5);
  const LoadedSurface vtp = read_surface(dir / "s.vtp");  // quads split on reading
  EXPECT_EQ(vtp.surface.num_triangles(), 64);
  EXPECT_NEAR(enclosed_volume(vtp.surface.points, vtp.surface.triangles), 12.0, 1e-9);
  EXPECT_THROW(write_surface_mesh(dir / "s.obj", m, 0), InputError);
}

}  // namespace
}  // namespace femesh

// A unit sphere meshed with `femesh mesh --ogrid`: the peer to beat is
// OpenFOAM blockMesh's hand-built 7-block O-grid of the same sphere (minimum
// scaled Jacobian 0.577, mean 0.95 at 64 375 cells; ../shared/peers/README.md).
// The sphere is an icosphere generated here (no data file needed).
#include <gtest/gtest.h>

#include <array>
#include <map>

#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/quality/check_hex_topology.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"

namespace femesh {
namespace {

// An icosahedron subdivided `levels` times, its points on the unit sphere.
TriangleSurface icosphere(int levels) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  TriangleSurface s;
  s.points = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (Vec3& p : s.points) p.normalize();
  for (int l = 0; l < levels; ++l) {
    std::map<std::pair<Index, Index>, Index> middle;
    auto mid = [&](Index a, Index b) {
      const auto key = std::minmax(a, b);
      const auto it = middle.find(key);
      if (it != middle.end()) return it->second;
      s.points.push_back((s.points[a] + s.points[b]).normalized());
      const Index m = static_cast<Index>(s.points.size() - 1);
      middle.emplace(key, m);
      return m;
    };
    std::vector<Tri> next;
    for (const Tri& f : s.triangles) {
      const Index a = mid(f[0], f[1]), b = mid(f[1], f[2]), c = mid(f[2], f[0]);
      next.push_back({f[0], a, c});
      next.push_back({f[1], b, a});
      next.push_back({f[2], c, b});
      next.push_back({a, b, c});
    }
    s.triangles = std::move(next);
  }
  return s;
}

TEST(SphereOGrid, BeatsBlockMeshsHandBuiltSevenBlockOGrid) {
  const TriangleSurface sphere = icosphere(5);  // 20 480 triangles, as the peer's STL
  MeshSurfaceOptions options;
  options.seeds.divisions = Divisions{24, 24, 24};
  options.ogrid = OGrid{};
  PhaseLog log;
  const MeshSurfaceResult r = mesh_surface(sphere, options, log);
  EXPECT_EQ(r.summary.num_nonpositive_jacobian, 0);
  EXPECT_EQ(r.untangle.num_inverted_after, 0);
  EXPECT_GT(r.summary[HexMetric::scaled_jacobian].min, 0.577);
  EXPECT_GT(r.summary[HexMetric::scaled_jacobian].mean, 0.95);
  const HexTopologyReport t = check_hex_topology(r.mesh);
  EXPECT_EQ(t.num_faces_shared_by_more_than_two, 0);
  EXPECT_TRUE(t.boundary_closed());
  // The volume of the unit ball, within the faceting of the icosphere.
  double volume = 0;  // exact, the integral of det J
  for (const Hex& h : r.mesh.hexes) {
    HexCorners x;
    for (int c = 0; c < 8; ++c) x[c] = r.mesh.nodes[h[c]];
    volume += exact_hex_volume(x);
  }
  EXPECT_NEAR(volume / (4.0 / 3.0 * 3.14159265358979), 1.0, 0.01);
  std::cout << r.mesh.num_hexes() << " hexes, min scaled Jacobian "
            << r.summary[HexMetric::scaled_jacobian].min << ", mean "
            << r.summary[HexMetric::scaled_jacobian].mean << "\n";
}

}  // namespace
}  // namespace femesh

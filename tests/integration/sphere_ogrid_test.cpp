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
#include "support/icosphere.hpp"

namespace femesh {
namespace {

TEST(SphereOGrid, BeatsBlockMeshsHandBuiltSevenBlockOGrid) {
  const TriangleSurface sphere =
      test::make_icosphere(1.0, 5);  // 20 480 triangles, as the peer's STL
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

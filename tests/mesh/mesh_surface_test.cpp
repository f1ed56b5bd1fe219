// The whole one-block job on the built-in sample: valid, on the surface, and
// reproducible bit for bit at any thread count (a project rebuilds exactly).
#include "femesh/mesh/mesh_surface.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "femesh/core/error.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/sample_phalanx.hpp"

namespace femesh {
namespace {

MeshSurfaceResult mesh_sample(int threads) {
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  const TriangleSurface surface = make_sample_phalanx();
  MeshSurfaceOptions options;
  options.seeds.element_size = 1.0;
  PhaseLog log;
  return mesh_surface(surface, options, log);
}

TEST(MeshSurface, SampleIsValidAndOnTheSurface) {
  const MeshSurfaceResult r = mesh_sample(2);
  EXPECT_GT(r.mesh.num_hexes(), 3000);
  EXPECT_EQ(r.summary.num_nonpositive_jacobian, 0);
  EXPECT_EQ(r.untangle.num_inverted_after, 0);  // every hex proven valid (Bernstein)
  const TriangleSurface surface = make_sample_phalanx();
  const ClosestPointIndex index(surface);
  for (Index n = 0; n < r.mesh.num_nodes(); ++n) {
    if (r.mesh.node_on_surface[n]) {
      ASSERT_LT(index.closest(r.mesh.nodes[n]).distance_squared, 1e-18) << "node " << n;
    }
  }
  // One block: its 6 faces are the exterior faces, and record their hexes.
  ASSERT_EQ(r.exterior_faces.size(), 6u);
  for (const ExteriorBlockFace& f : r.exterior_faces) EXPECT_FALSE(f.hexes.empty());
  EXPECT_GT(r.surface_smoothing.iterations, 0);
  EXPECT_GT(r.interior_smoothing.iterations, 0);
}

TEST(MeshSurface, IsBitForBitReproducibleAtAnyThreadCount) {
  const MeshSurfaceResult one = mesh_sample(1), two = mesh_sample(2);
  ASSERT_EQ(one.mesh.nodes.size(), two.mesh.nodes.size());
  for (size_t n = 0; n < one.mesh.nodes.size(); ++n)
    ASSERT_EQ(one.mesh.nodes[n], two.mesh.nodes[n]) << "node " << n;
  EXPECT_EQ(one.mesh.hexes, two.mesh.hexes);
}

// The element limit counts what the mesh will have: the O-grid's blocks and
// the boundary layer's hexes, not only the seeds' I*J*K; refused before any
// meshing, naming the counts.
TEST(MeshSurface, TheElementLimitCountsTheOgridAndTheLayer) {
  const TriangleSurface surface = make_sample_phalanx();
  MeshSurfaceOptions options;
  options.seeds.divisions = Divisions{4, 4, 12};  // 192 by the seeds
  options.ogrid = OGrid{};
  options.meshing.optimize = false;
  PhaseLog log;
  const MeshSurfaceResult r = mesh_surface(surface, options, log);
  ASSERT_GT(r.mesh.num_hexes(), 192);
  // Exactly the mesh's count passes; one fewer is refused.
  options.seeds.max_hexes = r.mesh.num_hexes();
  EXPECT_EQ(mesh_surface(surface, options, log).mesh.num_hexes(), r.mesh.num_hexes());
  options.seeds.max_hexes = r.mesh.num_hexes() - 1;
  try {
    mesh_surface(surface, options, log);
    FAIL() << "not refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("boundary layer"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find(std::to_string(r.mesh.num_hexes())), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace femesh

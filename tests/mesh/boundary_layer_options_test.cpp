// The boundary layer in the meshing job: the project file's key, the block
// faces' provenance on the layered mesh (for node sets and surfaces by block
// face), the blocks' own divisions without it, and the last, surface-fixed
// improvement: boundary and volume untouched, the worst hex no worse.
#include <gtest/gtest.h>

#include <algorithm>

#include "femesh/core/error.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/project/meshing_option_table.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"
#include "femesh/surface/sample_phalanx.hpp"

namespace femesh {
namespace {

// surface_fixed: the last phases, with every surface node fixed.
MeshSurfaceResult mesh_sample(bool layer, bool surface_fixed = true) {
  MeshSurfaceOptions options;
  options.seeds.element_size = 1.5;
  options.meshing.boundary_layer = layer;
  options.meshing.interior_improvement = surface_fixed;
  if (!surface_fixed) options.meshing.interior_search.sweeps = 0;
  // The surface-fixed passes alone (the search with surface nodes sliding,
  // between them, is guarded_smoothing_test's).
  options.meshing.surface_search.sweeps = 0;
  PhaseLog log;
  return mesh_surface(make_sample_phalanx(), options, log);
}

TEST(BoundaryLayerOptions, ProjectFileKey) {
  EXPECT_TRUE(project_meshing_options(nlohmann::json::object()).boundary_layer);
  EXPECT_FALSE(project_meshing_options({{"boundary_layer", false}}).boundary_layer);
  EXPECT_TRUE(project_meshing_options({{"boundary_layer", true}}).boundary_layer);
  EXPECT_THROW(project_meshing_options({{"boundary_layer", 1}}, "p.femesh.json"), InputError);
  try {
    project_meshing_options({{"boundary_layr", true}}, "p.femesh.json");
    FAIL() << "an unknown key must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("boundary_layer"), std::string::npos) << e.what();
  }
}

TEST(BoundaryLayerOptions, ExteriorFacesNameTheLayersHexes) {
  const MeshSurfaceResult r = mesh_sample(true);
  ASSERT_TRUE(r.layer.inserted);
  const Index blocks_hexes = r.divisions[0] * r.divisions[1] * r.divisions[2];
  EXPECT_EQ(r.mesh.num_hexes(), blocks_hexes + r.layer.hexes);
  // Every layer hex is on exactly one block face, its S2 face made of that
  // face's nodes; the layer has one hex per boundary quad of the block.
  ASSERT_EQ(r.exterior_faces.size(), 6u);
  std::vector<int> uses(r.mesh.hexes.size(), 0);
  Index quads = 0;
  for (const ExteriorBlockFace& f : r.exterior_faces) {
    const int a = f.side / 2;
    quads += r.divisions[(a + 1) % 3] * r.divisions[(a + 2) % 3];
    for (Index h : f.hexes) {
      ASSERT_GE(h, blocks_hexes);
      ++uses[h];
      for (int c = 4; c < 8; ++c)
        EXPECT_TRUE(std::binary_search(f.nodes.begin(), f.nodes.end(), r.mesh.hexes[h][c]));
    }
  }
  EXPECT_EQ(quads, r.layer.hexes);
  for (Index h = blocks_hexes; h < r.mesh.num_hexes(); ++h) EXPECT_EQ(uses[h], 1) << h;
  ASSERT_EQ(r.mesh.hex_block.size(), r.mesh.hexes.size());
  EXPECT_EQ(r.feature_node.size(), r.mesh.nodes.size());
  EXPECT_EQ(r.summary.num_invalid, 0);
}

TEST(BoundaryLayerOptions, OffGivesTheBlocksOwnDivisions) {
  const MeshSurfaceResult r = mesh_sample(false);
  EXPECT_FALSE(r.layer.inserted);
  EXPECT_EQ(r.mesh.num_hexes(), r.divisions[0] * r.divisions[1] * r.divisions[2]);
}

double mesh_volume(const HexMesh& mesh) {
  double v = 0;
  for (const Hex& h : mesh.hexes) {
    HexCorners x;
    for (int k = 0; k < 8; ++k) x[k] = mesh.nodes[h[k]];
    v += exact_hex_volume(x);
  }
  return v;
}

TEST(BoundaryLayerOptions, SurfaceFixedImprovementKeepsTheBoundary) {
  const MeshSurfaceResult without = mesh_sample(true, false);
  ASSERT_FALSE(without.layer.interior);
  // The same job with the last phases: they start from `without` (the job is
  // deterministic) and may move only nodes off the surface.
  const MeshSurfaceResult with = mesh_sample(true, true);
  ASSERT_TRUE(with.layer.interior);
  EXPECT_GT(with.layer.search.sweeps, 0);
  EXPECT_EQ(without.layer.search.sweeps, 0);
  ASSERT_EQ(with.mesh.nodes.size(), without.mesh.nodes.size());
  Index moved = 0;
  for (size_t n = 0; n < with.mesh.nodes.size(); ++n) {
    if (with.mesh.node_on_surface[n] != 0) {
      ASSERT_EQ(with.mesh.nodes[n], without.mesh.nodes[n]) << "surface node " << n;
    } else {
      moved += with.mesh.nodes[n] != without.mesh.nodes[n];
    }
  }
  EXPECT_GT(moved, 0);
  // A valid mesh's volume is what its boundary encloses.
  const double v0 = mesh_volume(without.mesh);
  EXPECT_NEAR(mesh_volume(with.mesh), v0, 1e-9 * v0);
  EXPECT_EQ(with.summary.num_invalid, 0);
  // `with` starts its surface-fixed phases where `without` ended its layer's
  // guarded smoothing (the layer's thickness is restored after both, so it
  // may move either's final minimum).
  const double before = without.layer.guarded.min_scaled_jacobian_after;
  EXPECT_NEAR(with.layer.interior->min_scaled_jacobian_before, before, 1e-9);
  EXPECT_GE(with.summary[HexMetric::scaled_jacobian].min, before);
}

}  // namespace
}  // namespace femesh

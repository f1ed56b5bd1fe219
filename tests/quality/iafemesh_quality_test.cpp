// Quality of IA-FEMesh's own meshes (../shared/data/meshes): the defects its
// README states, found again by femesh, and checked independently with
// vtkMeshQuality from Python while writing these tests.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "femesh/io/read_hex_mesh.hpp"
#include "femesh/quality/check_hex_topology.hpp"
#include "femesh/quality/hex_quality.hpp"

namespace femesh {
namespace {

std::filesystem::path shared_mesh(const std::string& name) {
  return std::filesystem::path(FEMESH_SHARED_DATA) / "meshes" / name;
}

#define SKIP_IF_MISSING(path) \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared test data missing: " << (path)

TEST(QualityIafemesh, FingerVtkHasFourInvertedCorners) {
  const auto path = shared_mesh("iafemesh_finger_hex.vtk");
  SKIP_IF_MISSING(path);
  const HexMesh mesh = read_hex_mesh(path);
  ASSERT_EQ(mesh.num_hexes(), 980);
  const HexQuality q = compute_hex_quality(mesh.nodes, mesh.hexes);
  int negative_corner = 0;
  for (double d : q.min_corner_det) negative_corner += d < 0.0 ? 1 : 0;
  EXPECT_EQ(negative_corner, 4);
  const QualitySummary s = summarize_quality(q);
  EXPECT_EQ(s.num_nonpositive_jacobian, 4);
  EXPECT_EQ(s.num_invalid_at_corners, 4);
  EXPECT_NEAR(s[HexMetric::scaled_jacobian].min, -0.10, 0.005);  // -0.0970 by vtkMeshQuality
  EXPECT_TRUE(check_hex_topology(mesh).boundary_closed());
}

// The .inp beside it is a different, smaller mesh of the same finger (882
// hexes, 1232 nodes; meshio agrees), with 2 inverted elements.
TEST(QualityIafemesh, FingerInpHasTwoInvertedElements) {
  const auto path = shared_mesh("iafemesh_finger_hex.inp");
  SKIP_IF_MISSING(path);
  const HexMesh mesh = read_hex_mesh(path);
  ASSERT_EQ(mesh.num_hexes(), 882);
  const QualitySummary s = summarize_quality(compute_hex_quality(mesh.nodes, mesh.hexes));
  EXPECT_EQ(s.num_nonpositive_jacobian, 2);
  EXPECT_NEAR(s[HexMetric::scaled_jacobian].min, -0.034, 0.001);
}

TEST(QualityIafemesh, FullMeshHasHundredsOfInvalidElements) {
  const auto path = shared_mesh("iafemesh_FullMesh.vtk");
  SKIP_IF_MISSING(path);
  const HexMesh mesh = read_hex_mesh(path);
  ASSERT_EQ(mesh.num_hexes(), 3500);
  const HexQuality q = compute_hex_quality(mesh.nodes, mesh.hexes);
  const QualitySummary s = summarize_quality(q);
  EXPECT_EQ(s.num_invalid_at_corners, 424);
  // One more has positive corners but a Bernstein coefficient <= 0 inside.
  EXPECT_EQ(s.num_invalid, 425);
  EXPECT_EQ(s.num_nonpositive_jacobian, 425);
  int undefined = 0;
  for (double v : q[HexMetric::scaled_jacobian]) undefined += v >= 1e30 ? 1 : 0;
  EXPECT_EQ(undefined, 2);  // degenerate: Verdict's 1e30, summarized as -1
  EXPECT_DOUBLE_EQ(s[HexMetric::scaled_jacobian].min, -1.0);
}

}  // namespace
}  // namespace femesh

// The boundary layer's thickness restored (layer_thickness.hpp) on a grid of
// cubes: its target at insertion, copies pushed toward the surface brought
// back to it, the mesh kept valid and its minimum scaled Jacobian kept.
#include "femesh/mesh/layer_thickness.hpp"

#include <gtest/gtest.h>

#include "femesh/core/error.hpp"
#include "femesh/mesh/guarded_smoothing.hpp"
#include "femesh/mesh/insert_boundary_layer.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"
#include "support/hex_validity.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

Index invalid_hexes(const HexMesh& m) { return test::num_not_proven_valid(m); }

double thickness(const HexMesh& m, const BoundaryLayer& layer, size_t k) {
  return (m.nodes[layer.first_copy + k] - m.nodes[layer.outer_nodes[k]]).norm();
}

// The copy of the node at the centre of the grid's face z = 0.
size_t bottom_centre(const HexMesh& m, const BoundaryLayer& layer) {
  for (size_t k = 0; k < layer.outer_nodes.size(); ++k)
    if ((m.nodes[layer.outer_nodes[k]] - Vec3(2, 2, 0)).norm() < 1e-12) return k;
  ADD_FAILURE() << "no boundary node at (2, 2, 0)";
  return 0;
}

// A 4^3 grid of unit cubes with its boundary layer, and the copy of the node
// at the centre of its face z = 0: the case every test below bends.
struct BottomCopy {
  HexMesh m = test::structured_hex_grid(4, 4, 4);
  BoundaryLayer layer = insert_boundary_layer(m);
  size_t k = bottom_centre(m, layer);
  Index copy = layer.first_copy + static_cast<Index>(k);
  Vec3 outer = m.nodes[layer.outer_nodes[k]];
};

TEST(LayerThickness, TargetIsAFractionOfTheBoundaryEdges) {
  HexMesh m = test::structured_hex_grid(4, 4, 4);
  const BoundaryLayer layer = insert_boundary_layer(m, {.thickness = 0.35});
  ASSERT_EQ(layer.thickness.size(), layer.outer_nodes.size());
  // A face node of unit cubes: boundary edges of length 1, target 0.35; it
  // starts 0.7 of the way to its hexes' mean centroid, 0.5 inward.
  const size_t k = bottom_centre(m, layer);
  EXPECT_NEAR(layer.thickness[k], 0.35, 1e-12);
  EXPECT_NEAR(thickness(m, layer, k), 0.35, 1e-12);
  for (double t : layer.thickness) EXPECT_GT(t, 0.0);
}

TEST(LayerThickness, ThinCopiesGoBackKeepingValidityAndQuality) {
  HexMesh m = test::structured_hex_grid(4, 4, 4);
  const BoundaryLayer layer = insert_boundary_layer(m);
  const size_t k = bottom_centre(m, layer);
  // Squash the layer at that node to 5 % of its target, as the searches did.
  const Index copy = layer.first_copy + static_cast<Index>(k);
  const Vec3 outer = m.nodes[layer.outer_nodes[k]];
  m.nodes[copy] = outer + 0.05 * layer.thickness[k] * (m.nodes[copy] - outer).normalized();
  ASSERT_EQ(invalid_hexes(m), 0);
  const double min_before = mesh_min_scaled_jacobian(m);
  const LayerThicknessReport r = restore_layer_thickness(m, layer);
  EXPECT_EQ(r.thin_before, 1);
  EXPECT_EQ(r.thin_after, 0);
  EXPECT_GE(r.moves, 1);
  EXPECT_NEAR(r.min_ratio_before, 0.05, 1e-9);
  EXPECT_NEAR(thickness(m, layer, k), layer.thickness[k], 1e-12);
  EXPECT_EQ(invalid_hexes(m), 0);
  EXPECT_GE(mesh_min_scaled_jacobian(m), min_before);
}

TEST(LayerThickness, AMoveThatWouldSpoilTheMeshIsNotMade) {
  auto [m, layer, k, copy, outer] = BottomCopy();
  m.nodes[copy] = outer + Vec3(0, 0, 0.02);
  // The interior node above the copy comes down to just above the target:
  // the copy's way back would make its hexes' edges to it a sliver, and the
  // mesh's worst hex worse.
  const Index above = 2 + 5 * (2 + 5 * 1);  // grid node (2, 2, 1)
  m.nodes[above] = outer + Vec3(0, 0, 0.31);
  ASSERT_EQ(invalid_hexes(m), 0);
  const double min_before = mesh_min_scaled_jacobian(m);
  const LayerThicknessReport r = restore_layer_thickness(m, layer);
  EXPECT_EQ(r.thin_before, 1);
  EXPECT_EQ(invalid_hexes(m), 0);
  EXPECT_GE(mesh_min_scaled_jacobian(m), min_before);
  // Whatever it kept, no edge at the copy is shorter than it was or than the minimum.
  EXPECT_GE((m.nodes[above] - m.nodes[copy]).norm(),
            std::min(0.29, 0.8 * layer.thickness[k]) - 1e-12);
}

// Where the block mesh's outer hex is thinner than the layer's target, the
// copy alone cannot go out to it (it would pass the interior node behind
// it and fold the hexes between): the node behind follows.
TEST(LayerThickness, TheNodeBehindFollowsWhereTheCopyAloneWouldFold) {
  for (const double follows : {1.0, 0.0}) {
    auto [m, layer, k, copy, outer] = BottomCopy();
    const Index above = 2 + 5 * (2 + 5 * 1);  // grid node (2, 2, 1), behind the copy
    m.nodes[copy] = outer + Vec3(0, 0, 0.1 * layer.thickness[k]);
    m.nodes[above] = outer + Vec3(0, 0, 0.5 * layer.thickness[k]);
    ASSERT_EQ(invalid_hexes(m), 0);
    const double min_before = mesh_min_scaled_jacobian(m);
    const Vec3 above_before = m.nodes[above];
    const LayerThicknessReport r = restore_layer_thickness(m, layer, {.behind_follows = follows});
    EXPECT_EQ(r.thin_before, 1);
    EXPECT_EQ(invalid_hexes(m), 0);
    EXPECT_GE(mesh_min_scaled_jacobian(m), min_before - 1e-12);
    if (follows > 0) {
      // Out to its target, the node behind moved up as far, so the edge
      // between them kept its length.
      EXPECT_EQ(r.thin_after, 0);
      EXPECT_NEAR(thickness(m, layer, k), layer.thickness[k], 1e-12);
      EXPECT_NEAR((m.nodes[above] - m.nodes[copy]).norm(), 0.4 * layer.thickness[k], 1e-12);
      EXPECT_GT(m.nodes[above].z(), above_before.z());
    } else {
      // Alone the copy stops short of its target.
      EXPECT_EQ(r.thin_after, 1);
      EXPECT_LT(thickness(m, layer, k), 0.8 * layer.thickness[k]);
      EXPECT_EQ(m.nodes[above], above_before);
    }
  }
}

// A copy that slid sideways, its own edge nearly along the surface, goes
// back along the surface's inward normal.
TEST(LayerThickness, ASlidCopyGoesBackAlongTheInwardNormal) {
  auto [m, layer, k, copy, outer] = BottomCopy();
  m.nodes[copy] = outer + Vec3(0.1, 0, 0.05);
  ASSERT_EQ(invalid_hexes(m), 0);
  const double min_before = mesh_min_scaled_jacobian(m);
  const LayerThicknessReport r = restore_layer_thickness(m, layer);
  EXPECT_EQ(r.thin_after, 0);
  EXPECT_EQ(invalid_hexes(m), 0);
  EXPECT_GE(mesh_min_scaled_jacobian(m), min_before - 1e-12);
  EXPECT_GE(thickness(m, layer, k), 0.8 * layer.thickness[k]);
  // The surface is z = 0, inward +z: the copy stands off it by its thickness.
  EXPECT_GE(m.nodes[copy].z() - outer.z(), 0.8 * layer.thickness[k] * 0.7);
}

TEST(LayerThickness, OffAndMismatchedLayer) {
  HexMesh m = test::structured_hex_grid(3, 3, 3);
  BoundaryLayer layer = insert_boundary_layer(m);
  const std::vector<Vec3> before = m.nodes;
  const LayerThicknessReport r = restore_layer_thickness(m, layer, {.min_fraction = 0});
  EXPECT_EQ(r.moves, 0);
  EXPECT_EQ(m.nodes, before);
  layer.thickness.pop_back();
  EXPECT_THROW(restore_layer_thickness(m, layer), InputError);
}

}  // namespace
}  // namespace femesh

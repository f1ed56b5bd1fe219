#include "femesh/blocks/fit_block.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

// A closed box surface [0,a]x[0,b]x[0,c] as 12 triangles, then rotated.
TriangleSurface box_surface(const Vec3& size, const Mat3& rotation) {
  TriangleSurface s;
  for (int c = 0; c < 8; ++c) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = hex::kCornerUvw[c][a] * size[a];
    s.points.push_back(rotation * p);
  }
  for (const auto& f : hex::kFaces) {
    s.triangles.push_back({f[0], f[1], f[2]});
    s.triangles.push_back({f[0], f[2], f[3]});
  }
  return s;
}

TEST(BlocksFitBlock, AxisAlignedIsTheBoundingBoxWithPadding) {
  const TriangleSurface s = box_surface({3, 2, 1}, Mat3::Identity());
  const FittedBlock b = fit_block(s, {.padding = 0.5});
  EXPECT_TRUE(b.corners[0].isApprox(Vec3(-0.5, -0.5, -0.5)));
  EXPECT_TRUE(b.corners[6].isApprox(Vec3(3.5, 2.5, 1.5)));
  EXPECT_GT(block_orientation(b.corners), 0);
  EXPECT_NEAR(b.extent[0], 4.0, 1e-12);
}

TEST(BlocksFitBlock, OrientedFollowsARotatedBox) {
  const Mat3 rot = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const TriangleSurface s = box_surface({6, 3, 1.5}, rot);
  const FittedBlock aligned = fit_block(s, {.alignment = BlockAlignment::axes});
  const FittedBlock oriented = fit_block(s, {.alignment = BlockAlignment::principal});
  EXPECT_EQ(aligned.alignment, BlockAlignment::axes);
  EXPECT_EQ(oriented.alignment, BlockAlignment::principal);
  // The oriented block has the box's own extents (in some axis order); the
  // axis-aligned one is larger.
  std::array<double, 3> e{oriented.extent[0], oriented.extent[1], oriented.extent[2]};
  std::sort(e.begin(), e.end());
  EXPECT_NEAR(e[0], 1.5, 1e-9);
  EXPECT_NEAR(e[1], 3.0, 1e-9);
  EXPECT_NEAR(e[2], 6.0, 1e-9);
  EXPECT_GT(aligned.extent.prod(), 1.2 * oriented.extent.prod());
  EXPECT_GT(block_orientation(oriented.corners), 0);
  EXPECT_NEAR(oriented.axes.determinant(), 1.0, 1e-12);
}

TEST(BlocksFitBlock, TighterTakesTheSmallerBoxAndAxesOnATie) {
  // Rotated: the oriented box is the box itself, far smaller than the bounding box.
  const Mat3 rot = Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()).toRotationMatrix();
  const FittedBlock rotated = fit_block(box_surface({6, 3, 1.5}, rot), {});
  EXPECT_EQ(rotated.alignment, BlockAlignment::principal);
  EXPECT_NEAR(rotated.extent.prod(), 6 * 3 * 1.5, 1e-9);
  // Axis-aligned already: the same volume both ways, so the bounding box,
  // with the identity frame exactly.
  const FittedBlock aligned = fit_block(box_surface({3, 2, 1}, Mat3::Identity()), {});
  EXPECT_EQ(aligned.alignment, BlockAlignment::axes);
  EXPECT_EQ(aligned.axes, Mat3::Identity());
  // Slightly rotated (the oriented box 1 % smaller, under kTighterBy): the bounding box.
  const Mat3 tilt = Eigen::AngleAxisd(0.003, Vec3(0, 0, 1)).toRotationMatrix();
  const FittedBlock tilted = fit_block(box_surface({3, 2, 1}, tilt), {});
  const FittedBlock tilted_box =
      fit_block(box_surface({3, 2, 1}, tilt), {.alignment = BlockAlignment::principal});
  ASSERT_GT(tilted_box.extent.prod(), (1 - kTighterBy) * tilted.extent.prod());
  EXPECT_EQ(tilted.alignment, BlockAlignment::axes);
  EXPECT_STREQ(alignment_name(BlockAlignment::tighter), "tighter");
}

TEST(BlocksFitBlock, RejectsEmptySurfaceAndNegativePadding) {
  EXPECT_THROW(fit_block(TriangleSurface{}, {}), InputError);
  const TriangleSurface s = box_surface({1, 1, 1}, Mat3::Identity());
  EXPECT_THROW(fit_block(s, {.padding = -1}), InputError);
}

}  // namespace
}  // namespace femesh

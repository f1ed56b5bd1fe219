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
  const FittedBlock aligned = fit_block(s, {});
  const FittedBlock oriented = fit_block(s, {.oriented = true});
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

TEST(BlocksFitBlock, RejectsEmptySurfaceAndNegativePadding) {
  EXPECT_THROW(fit_block(TriangleSurface{}, {}), InputError);
  const TriangleSurface s = box_surface({1, 1, 1}, Mat3::Identity());
  EXPECT_THROW(fit_block(s, {.padding = -1}), InputError);
}

}  // namespace
}  // namespace femesh

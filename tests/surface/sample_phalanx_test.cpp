#include "femesh/surface/sample_phalanx.hpp"

#include <gtest/gtest.h>

#include "femesh/core/error.hpp"
#include "femesh/surface/diagnose_surface.hpp"

namespace femesh {
namespace {

TEST(SurfaceSamplePhalanx, ClosedManifoldOutwardGenusZero) {
  const TriangleSurface s = make_sample_phalanx();
  const SurfaceDiagnosis d = diagnose_surface(s);
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.manifold());
  EXPECT_TRUE(d.orientation_consistent);
  EXPECT_FALSE(d.inside_out);
  EXPECT_GT(d.signed_volume, 0.0);
  EXPECT_EQ(d.num_components, 1);
  EXPECT_EQ(d.euler_characteristic, 2);
  EXPECT_EQ(d.num_degenerate_triangles, 0);
  EXPECT_TRUE(d.defects().empty());
  EXPECT_EQ(d.units_guess, "mm");
  EXPECT_EQ(s.num_points(), 64 * 63 + 2);
  EXPECT_EQ(s.num_triangles(), 2 * 64 * 63);
}

TEST(SurfaceSamplePhalanx, SizeAndAsymmetry) {
  const SurfaceDiagnosis d = diagnose_surface(make_sample_phalanx());
  const Vec3 size = d.bounds.size();
  EXPECT_NEAR(size.x(), 40.0, 1.0);
  EXPECT_NEAR(size.y(), 12.0, 1.0);
  EXPECT_NEAR(size.z(), 10.0, 1.0);
  // Not mirror-symmetric across x = centre: the base is wider than the head.
  EXPECT_GT(std::abs(d.bounds.center().x()), 0.1);
  // Roughly a bone's volume: between a thin rod and the bounding box.
  EXPECT_GT(d.enclosed_volume, 0.2 * size.prod());
  EXPECT_LT(d.enclosed_volume, 0.8 * size.prod());
}

TEST(SurfaceSamplePhalanx, ScalesWithLengthAndResolution) {
  const SurfaceDiagnosis d =
      diagnose_surface(make_sample_phalanx({.length = 80.0, .resolution = 16}));
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.manifold());
  EXPECT_GT(d.signed_volume, 0.0);
  EXPECT_EQ(d.num_triangles, 2 * 16 * 15);
  EXPECT_NEAR(d.bounds.size().x(), 80.0, 2.0);
}

TEST(SurfaceSamplePhalanx, BadOptionsThrow) {
  EXPECT_THROW(make_sample_phalanx({.resolution = 3}), InputError);
  EXPECT_THROW(make_sample_phalanx({.length = 0.0}), InputError);
  EXPECT_THROW(make_sample_phalanx({.length = std::nan("")}), InputError);
}

}  // namespace
}  // namespace femesh

// The generated shapes of other genera: closed, manifold, outward, with the
// Euler characteristic of their genus and, where it is known in closed form,
// their volume.
#include "femesh/surface/sample_shapes.hpp"

#include <gtest/gtest.h>

#include <numbers>

#include "femesh/core/error.hpp"
#include "femesh/surface/diagnose_surface.hpp"

namespace femesh {
namespace {

void expect_closed(const TriangleSurface& s, Index euler) {
  const SurfaceDiagnosis d = diagnose_surface(s);
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.manifold());
  EXPECT_TRUE(d.orientation_consistent);
  EXPECT_GT(d.signed_volume, 0);  // outward
  EXPECT_EQ(d.num_components, 1);
  EXPECT_EQ(d.euler_characteristic, euler);
}

TEST(SampleShapes, TorusIsGenusOneWithItsVolume) {
  const TriangleSurface s = make_torus(20, 7, 96);
  expect_closed(s, 0);
  const double exact = 2 * std::numbers::pi * std::numbers::pi * 20 * 7 * 7;
  EXPECT_NEAR(diagnose_surface(s).enclosed_volume / exact, 1.0, 0.005);
}

TEST(SampleShapes, ThinRingIsGenusOne) { expect_closed(make_thin_ring(), 0); }

TEST(SampleShapes, DoubleTorusIsGenusTwo) { expect_closed(make_double_torus(), -2); }

TEST(SampleShapes, VertebraLikeRingIsGenusOne) { expect_closed(make_vertebra_like(), 0); }

TEST(SampleShapes, RejectsBadSizes) {
  EXPECT_THROW(make_torus(5, 6), InputError);
  EXPECT_THROW(make_thin_ring(20, -1), InputError);
  EXPECT_THROW(make_double_torus(10, 6), InputError);
}

}  // namespace
}  // namespace femesh

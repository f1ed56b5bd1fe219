// The retries decide with the figures the report shows: the interior
// fallback, forced to run, records the scores the acceptance rule judged, and
// the result's quality summary (and a fresh measurement of the final mesh)
// equals the kept variant's.
#include <gtest/gtest.h>

#include <cmath>

#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/quality/variant_score.hpp"
#include "femesh/surface/sample_phalanx.hpp"
#include "femesh/surface/signed_volume.hpp"

namespace femesh {
namespace {

TEST(VariantAcceptance, TheFallbackDecidesWithTheReportedFigures) {
  const TriangleSurface surface = make_sample_phalanx();
  MeshSurfaceOptions options;
  options.seeds.element_size = 1.5;
  options.meshing.fallback_below = 2.0;  // every result is "poor": the other interior runs
  options.meshing.restore_validity = false;
  PhaseLog log;
  const MeshSurfaceResult r = mesh_surface(surface, options, log);
  const InteriorFallbackReport& f = r.interior_fallback;
  ASSERT_TRUE(f.ran);
  const VariantScore& first = f.first;
  const VariantScore& after = f.after;
  EXPECT_EQ(f.kept, better_variant(after, first));
  const VariantScore& result = f.kept ? after : first;
  // The report is the kept variant's, figure for figure.
  EXPECT_EQ(r.summary.num_invalid, result.invalid);
  EXPECT_EQ(r.summary[HexMetric::scaled_jacobian].min, result.min_scaled_jacobian);
  // And it is the final mesh's: measured afresh, the same.
  const double target = std::abs(signed_volume(surface));
  const VariantScore fresh = score_hexes(r.mesh.nodes, r.mesh.hexes, target);
  EXPECT_EQ(fresh.invalid, result.invalid);
  EXPECT_EQ(fresh.min_scaled_jacobian, result.min_scaled_jacobian);
  EXPECT_DOUBLE_EQ(fresh.volume_error, result.volume_error);
  // A volume error is a real figure: the mesh is close to the surface's volume.
  EXPECT_GT(result.volume_error, 0.0);
  EXPECT_LT(result.volume_error, 0.05);
}

}  // namespace
}  // namespace femesh

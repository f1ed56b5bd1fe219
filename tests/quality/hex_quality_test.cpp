// Tests of compute_hex_quality / summarize_quality / to_json against values
// computed by hand and against vtkMeshQuality (every metric, one at a time).
#include "femesh/quality/hex_quality.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <numbers>
#include <random>

#include "femesh/core/error.hpp"
#include "femesh/quality/verdict_api.hpp"
#include "quality/vtk_mesh_quality.hpp"

namespace femesh {
namespace {

constexpr Hex kFirstHex = {0, 1, 2, 3, 4, 5, 6, 7};

// The parallelepiped spanned by a, b, c at the origin, in VTK hex order.
std::vector<Vec3> parallelepiped(const Vec3& a, const Vec3& b, const Vec3& c) {
  return {Vec3::Zero(), a, a + b, b, c, a + c, a + b + c, b + c};
}

std::vector<Vec3> unit_cube() {
  return parallelepiped(Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ());
}

double value(const HexQuality& q, HexMetric m, size_t h = 0) { return q[m][h]; }

TEST(QualityHex, MetricNamesAreSnakeCase) {
  EXPECT_EQ(metric_name(HexMetric::volume), "volume");
  EXPECT_EQ(metric_name(HexMetric::jacobian), "jacobian");
  EXPECT_EQ(metric_name(HexMetric::scaled_jacobian), "scaled_jacobian");
  EXPECT_EQ(metric_name(HexMetric::edge_ratio), "edge_ratio");
  EXPECT_EQ(metric_name(HexMetric::max_aspect_frobenius), "max_aspect_frobenius");
  EXPECT_EQ(metric_name(HexMetric::mean_aspect_frobenius), "mean_aspect_frobenius");
  EXPECT_EQ(metric_name(HexMetric::relative_size_squared), "relative_size_squared");
  EXPECT_EQ(metric_name(HexMetric::distortion), "distortion");
  for (const HexMetricInfo& info : kHexMetricInfo) {
    EXPECT_EQ(info.name.find_first_not_of("abcdefghijklmnopqrstuvwxyz_"), std::string::npos);
    EXPECT_EQ(info.verdict_name.substr(0, 6), "v_hex_") << info.name;
    EXPECT_FALSE(info.meaning.empty()) << info.name;
    EXPECT_LE(info.full.lo, info.normal.lo) << info.name;
    EXPECT_GE(info.full.hi, info.normal.hi) << info.name;
    if (info.has_acceptable) {
      EXPECT_LE(info.normal.lo, info.acceptable.lo) << info.name;
      EXPECT_GE(info.normal.hi, info.acceptable.hi) << info.name;
    }
  }
  EXPECT_EQ(kHexMetrics.size(), 20u);  // every v_hex_* metric of VTK 9.1's Verdict
}

TEST(QualityHex, UnitCubeIsPerfect) {
  const HexQuality q = compute_hex_quality(unit_cube(), {kFirstHex});
  EXPECT_DOUBLE_EQ(value(q, HexMetric::volume), 1.0);
  EXPECT_DOUBLE_EQ(value(q, HexMetric::jacobian), 1.0);
  EXPECT_DOUBLE_EQ(value(q, HexMetric::scaled_jacobian), 1.0);
  EXPECT_DOUBLE_EQ(value(q, HexMetric::edge_ratio), 1.0);
  EXPECT_DOUBLE_EQ(value(q, HexMetric::max_aspect_frobenius), 1.0);
  EXPECT_DOUBLE_EQ(value(q, HexMetric::mean_aspect_frobenius), 1.0);
  EXPECT_DOUBLE_EQ(q.min_corner_det[0], 1.0);
  EXPECT_DOUBLE_EQ(q.min_jacobian_bound[0], 1.0);
  EXPECT_DOUBLE_EQ(q.reference_volume, 1.0);
  EXPECT_TRUE(q.valid(0));
  const QualitySummary s = summarize_quality(q);
  EXPECT_EQ(s.num_nonpositive_jacobian, 0);
  EXPECT_EQ(s.num_invalid, 0);
  for (HexMetric m : kHexMetrics) {
    EXPECT_EQ(s[m].num_outside_acceptable, 0) << metric_name(m);
    EXPECT_EQ(s[m].num_undefined, 0) << metric_name(m);
  }
}

// A parallelepiped with unit edges a = x, b = y and an edge c of length L at
// angle theta to a, in the x-z plane. Every corner matrix is [a b c] up to the
// order and signs of its columns, so every corner has
//   det = L sin(theta), normalized det = sin(theta),
//   Frobenius aspect |A| |A^-1| / 3 = sqrt(2 + L^2) sqrt(1 + L^2 + L^2 sin^2) / (3 L sin),
// (|A|^2 = 1 + 1 + L^2, |A^-1|^2 = (|b x c|^2 + |c x a|^2 + |a x b|^2) / det^2),
// and the edge ratio is L / 1.
TEST(QualityHex, ShearedParallelepipedMatchesClosedForm) {
  const double L = 2.0;
  for (const double degrees : {90.0, 60.0, 45.0, 30.0, 10.0}) {
    const double theta = degrees * std::numbers::pi / 180.0;
    const double s = std::sin(theta);
    const Vec3 c(L * std::cos(theta), 0.0, L * s);
    const HexQuality q =
        compute_hex_quality(parallelepiped(Vec3::UnitX(), Vec3::UnitY(), c), {kFirstHex});
    const double aspect = std::sqrt(2 + L * L) * std::sqrt(1 + L * L + L * L * s * s) / (3 * L * s);
    SCOPED_TRACE(degrees);
    EXPECT_NEAR(value(q, HexMetric::volume), L * s, 1e-12);
    EXPECT_NEAR(value(q, HexMetric::jacobian), L * s, 1e-12);
    EXPECT_NEAR(value(q, HexMetric::scaled_jacobian), s, 1e-12);
    EXPECT_NEAR(value(q, HexMetric::edge_ratio), L, 1e-12);
    EXPECT_NEAR(value(q, HexMetric::max_aspect_frobenius), aspect, 1e-12);
    EXPECT_NEAR(value(q, HexMetric::mean_aspect_frobenius), aspect, 1e-12);
    EXPECT_NEAR(q.min_corner_det[0], L * s, 1e-12);
  }
}

TEST(QualityHex, InvertedHexIsInvalid) {
  // The unit cube mirrored in z: top and bottom swapped.
  const std::vector<Vec3> nodes = parallelepiped(Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitZ());
  const HexQuality q = compute_hex_quality(nodes, {kFirstHex});
  EXPECT_DOUBLE_EQ(value(q, HexMetric::jacobian), -1.0);
  EXPECT_DOUBLE_EQ(value(q, HexMetric::scaled_jacobian), -1.0);
  EXPECT_DOUBLE_EQ(q.min_corner_det[0], -1.0);
  EXPECT_DOUBLE_EQ(q.min_jacobian_bound[0], -1.0);
  EXPECT_FALSE(q.valid(0));
  const QualitySummary s = summarize_quality(q);
  EXPECT_EQ(s.num_nonpositive_jacobian, 1);
  EXPECT_EQ(s.num_invalid, 1);
  EXPECT_EQ(s.num_invalid_at_corners, 1);
  EXPECT_EQ(s.num_scaled_jacobian_below_0_2, 1);
}

// tests/quality/jacobian_bernstein_test.cpp's hex: two nodes of the unit cube
// moved so that every corner determinant is >= 0.1 and Verdict's Jacobian
// (corners and centre) is positive, yet det J < 0 inside: invalid.
TEST(QualityHex, HexFoldedInsideWithPositiveCornersIsInvalid) {
  std::vector<Vec3> nodes = unit_cube();
  nodes[0] = Vec3(0.1, -0.8, 0.6);
  nodes[2] = Vec3(0.1, 2.0, 0.9);
  const HexQuality q = compute_hex_quality(nodes, {kFirstHex});
  EXPECT_GE(q.min_corner_det[0], 0.1 - 1e-12);
  EXPECT_GT(value(q, HexMetric::jacobian), 0.0);
  EXPECT_GT(value(q, HexMetric::scaled_jacobian), 0.0);
  EXPECT_LT(q.min_jacobian_bound[0], 0.0);
  EXPECT_FALSE(q.valid(0));
  const QualitySummary s = summarize_quality(q);
  EXPECT_EQ(s.num_invalid_at_corners, 0);  // the old, corner-only criterion misses it
  EXPECT_EQ(s.num_invalid, 1);
  EXPECT_EQ(s.num_nonpositive_jacobian, 1);
  EXPECT_LT(s.min_jacobian_bound.min, 0.0);
}

// The top face collapsed to one point (a pyramid): Verdict's scaled Jacobian is
// undefined (1e30) because of the zero-length edges, yet the hex is invalid.
TEST(QualityHex, DegenerateHexIsInvalidDespiteVerdictsScaledJacobian) {
  std::vector<Vec3> nodes = unit_cube();
  for (int c = 4; c < 8; ++c) nodes[static_cast<size_t>(c)] = Vec3(0.5, 0.5, 1.0);
  const HexQuality q = compute_hex_quality(nodes, {kFirstHex});
  EXPECT_EQ(value(q, HexMetric::scaled_jacobian), verdict::kUndefined);
  EXPECT_LE(q.min_corner_det[0], 0.0);
  const QualitySummary s = summarize_quality(q);
  EXPECT_EQ(s.num_nonpositive_jacobian, 1);
  EXPECT_EQ(s[HexMetric::scaled_jacobian].min, -1.0);  // 1e30 counted as -1
  EXPECT_EQ(s[HexMetric::scaled_jacobian].max, -1.0);
  EXPECT_EQ(s.num_scaled_jacobian_below_0_2, 1);
}

TEST(QualityHex, SummaryOfGoodInvertedAndDegenerate) {
  std::vector<Vec3> nodes = unit_cube();  // 0..7
  for (const Vec3& p : unit_cube())
    nodes.push_back(Vec3(p[0], p[1], -p[2]) + Vec3(3, 0, 0));            // 8..15
  for (const Vec3& p : unit_cube()) nodes.push_back(p + Vec3(6, 0, 0));  // 16..23
  for (int c = 20; c < 24; ++c) nodes[static_cast<size_t>(c)] = Vec3(6.5, 0.5, 1.0);
  std::vector<Hex> hexes = {kFirstHex, kFirstHex, kFirstHex};
  for (size_t h = 1; h < 3; ++h) {
    for (Index& n : hexes[h]) n += static_cast<Index>(8 * h);
  }
  const QualitySummary s = summarize_quality(compute_hex_quality(nodes, hexes));
  EXPECT_EQ(s.num_hexes, 3);
  EXPECT_EQ(s.num_nonpositive_jacobian, 2);
  EXPECT_EQ(s.num_scaled_jacobian_below_0_2, 2);
  EXPECT_DOUBLE_EQ(s[HexMetric::scaled_jacobian].min, -1.0);
  EXPECT_DOUBLE_EQ(s[HexMetric::scaled_jacobian].max, 1.0);
  EXPECT_DOUBLE_EQ(s[HexMetric::scaled_jacobian].mean, -1.0 / 3.0);
  EXPECT_DOUBLE_EQ(s.min_corner_det.max, 1.0);
  EXPECT_DOUBLE_EQ(s.min_corner_det.min, -1.0);
  EXPECT_DOUBLE_EQ(s[HexMetric::edge_ratio].min, 1.0);
  // Undefined values (1e30) are counted and kept out of the mean: the pyramid's
  // edge ratio, the inverted and the pyramid's aspect Frobenius.
  EXPECT_EQ(s[HexMetric::edge_ratio].num_undefined, 1);
  EXPECT_EQ(s[HexMetric::edge_ratio].max, verdict::kUndefined);
  EXPECT_DOUBLE_EQ(s[HexMetric::edge_ratio].mean, 1.0);
  EXPECT_EQ(s[HexMetric::max_aspect_frobenius].num_undefined, 2);
  EXPECT_DOUBLE_EQ(s[HexMetric::max_aspect_frobenius].mean, 1.0);
  EXPECT_EQ(s[HexMetric::scaled_jacobian].num_undefined, 1);
  // Outside Verdict's acceptable ranges: scaled Jacobian [0.5, 1] (inverted -1,
  // pyramid 1e30), shape [0.3, 1] (both 0), skew [0, 0.5] (none: all 0),
  // volume [0, 1e30] (the inverted -1); edge ratio has no acceptable range.
  EXPECT_EQ(s[HexMetric::scaled_jacobian].num_outside_acceptable, 2);
  EXPECT_EQ(s[HexMetric::shape].num_outside_acceptable, 2);
  EXPECT_EQ(s[HexMetric::skew].num_outside_acceptable, 0);
  EXPECT_EQ(s[HexMetric::volume].num_outside_acceptable, 1);
  EXPECT_EQ(s[HexMetric::edge_ratio].num_outside_acceptable, 0);
  EXPECT_EQ(s.num_invalid, 2);
  EXPECT_EQ(s.num_invalid_at_corners, 2);
  // The reference volume is the mean Verdict volume: (1 + -1 + 0.25) / 3.
  EXPECT_DOUBLE_EQ(s.reference_volume, 0.25 / 3.0);
}

TEST(QualityHex, OutsideAcceptableCountsAreExact) {
  // 10 parallelepipeds, shear angles 90, 81, ..., 9 degrees: scaled
  // Jacobian = sin(theta), acceptable [0.5, 1]: outside for theta < 30 degrees.
  std::vector<Vec3> nodes;
  std::vector<Hex> hexes;
  for (int i = 0; i < 10; ++i) {
    const double theta = (90.0 - 9.0 * i) * std::numbers::pi / 180.0;
    const Vec3 origin(3.0 * i, 0, 0);
    Hex hex;
    const std::vector<Vec3> p =
        parallelepiped(Vec3::UnitX(), Vec3::UnitY(), Vec3(std::cos(theta), 0, std::sin(theta)));
    for (size_t c = 0; c < 8; ++c) {
      hex[c] = static_cast<Index>(nodes.size());
      nodes.push_back(origin + p[c]);
    }
    hexes.push_back(hex);
  }
  const HexQuality q = compute_hex_quality(nodes, hexes);
  const QualitySummary s = summarize_quality(q);
  Index expected = 0;
  for (double v : q[HexMetric::scaled_jacobian]) expected += v < 0.5 ? 1 : 0;
  EXPECT_EQ(expected, 3);  // 27, 18 and 9 degrees: sin < 0.5 below 30
  EXPECT_EQ(s[HexMetric::scaled_jacobian].num_outside_acceptable, expected);
  EXPECT_EQ(s.num_scaled_jacobian_below_0_2, 1);  // 9 degrees: sin = 0.156
  EXPECT_EQ(s.num_invalid, 0);
}

TEST(QualityHex, EmptyMeshHasEmptySummary) {
  const HexQuality q = compute_hex_quality({}, {});
  EXPECT_TRUE(q.min_corner_det.empty());
  EXPECT_TRUE(q.min_jacobian_bound.empty());
  const QualitySummary s = summarize_quality(q);
  EXPECT_EQ(s.num_hexes, 0);
  EXPECT_EQ(s.num_nonpositive_jacobian, 0);
  EXPECT_EQ(s.num_invalid, 0);
  EXPECT_TRUE(to_json(s)["metrics"].is_object());
}

TEST(QualityHex, NodeIndexOutOfRangeThrows) {
  Hex bad = kFirstHex;
  bad[6] = 8;
  EXPECT_THROW(compute_hex_quality(unit_cube(), {bad}), InputError);
  bad[6] = -1;
  EXPECT_THROW(compute_hex_quality(unit_cube(), {bad}), InputError);
}

TEST(QualityHex, SummaryJsonHasEveryMetric) {
  const nlohmann::json j =
      to_json(summarize_quality(compute_hex_quality(unit_cube(), {kFirstHex})));
  EXPECT_EQ(j["num_hexes"], 1);
  EXPECT_EQ(j["num_nonpositive_jacobian"], 0);
  EXPECT_EQ(j["num_scaled_jacobian_below_0_2"], 0);
  EXPECT_EQ(j["num_invalid"], 0);
  EXPECT_EQ(j["num_invalid_at_corners"], 0);
  EXPECT_DOUBLE_EQ(j["reference_volume"].get<double>(), 1.0);
  for (const HexMetricInfo& info : kHexMetricInfo) {
    const nlohmann::json& mj = j["metrics"][std::string(info.name)];
    ASSERT_TRUE(mj.is_object()) << info.name;
    EXPECT_NEAR(mj["min"].get<double>(), info.unit_cube, 1e-12) << info.name;
    EXPECT_NEAR(mj["mean"].get<double>(), info.unit_cube, 1e-12) << info.name;
    EXPECT_NEAR(mj["max"].get<double>(), info.unit_cube, 1e-12) << info.name;
    EXPECT_EQ(mj["num_outside_acceptable"], 0) << info.name;
    EXPECT_EQ(mj["num_undefined"], 0) << info.name;
    if (info.has_acceptable) {
      EXPECT_EQ(mj["acceptable"], nlohmann::json({info.acceptable.lo, info.acceptable.hi}));
    } else {
      EXPECT_TRUE(mj["acceptable"].is_null()) << info.name;
    }
  }
  EXPECT_EQ(j["metrics"].size(), kHexMetrics.size() + 2);
  EXPECT_DOUBLE_EQ(j["metrics"]["min_corner_det"]["min"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(j["metrics"]["min_jacobian_bound"]["min"].get<double>(), 1.0);
}

// Verdict's (VTK 9.1) edge numbering: 0-1, 1-2, 2-3, 3-0, 4-5, 5-6, 6-7, 7-4,
// then 0-4, 1-5, 2-6, 3-7.
constexpr int kEdgeCorners[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                     {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

// VTK 9.1's Verdict misses the long edges of a hex stretched along 0-4: femesh
// computes the edge ratio itself.
TEST(QualityHex, EdgeRatioSeesEveryEdge) {
  const std::vector<Vec3> nodes = parallelepiped(Vec3::UnitX(), Vec3::UnitY(), 3 * Vec3::UnitZ());
  const HexQuality q = compute_hex_quality(nodes, {kFirstHex});
  EXPECT_DOUBLE_EQ(value(q, HexMetric::edge_ratio), 3.0);
  double x[8][3];
  for (int c = 0; c < 8; ++c) {
    for (int d = 0; d < 3; ++d) x[c][d] = nodes[static_cast<size_t>(c)][d];
  }
  EXPECT_DOUBLE_EQ(vtkverdict__v_hex_edge_ratio(8, x), 1.0);  // the bug, in case VTK fixes it
  std::vector<Vec3> collapsed = unit_cube();
  collapsed[1] = collapsed[0];
  EXPECT_EQ(value(compute_hex_quality(collapsed, {kFirstHex}), HexMetric::edge_ratio),
            verdict::kUndefined);
}

// VTK 9.1's Verdict divides its "undefined" by 3 (max, condition) or 24
// (mean) when a corner is folded; femesh returns the manual's DBL_MAX.
TEST(QualityHex, AspectFrobeniusOfAFoldedCornerIsUndefined) {
  const std::vector<Vec3> nodes = parallelepiped(Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitZ());
  const HexQuality q = compute_hex_quality(nodes, {kFirstHex});
  EXPECT_EQ(value(q, HexMetric::max_aspect_frobenius), verdict::kUndefined);
  EXPECT_EQ(value(q, HexMetric::condition), verdict::kUndefined);
  EXPECT_EQ(value(q, HexMetric::mean_aspect_frobenius), verdict::kUndefined);
  double x[8][3];
  for (int c = 0; c < 8; ++c) {
    for (int d = 0; d < 3; ++d) x[c][d] = nodes[static_cast<size_t>(c)][d];
  }
  // The defects, in case VTK fixes them.
  EXPECT_DOUBLE_EQ(vtkverdict__v_hex_max_aspect_frobenius(8, x), verdict::kUndefined / 3);
  EXPECT_DOUBLE_EQ(vtkverdict__v_hex_condition(8, x), verdict::kUndefined / 3);
  EXPECT_DOUBLE_EQ(vtkverdict__v_hex_med_aspect_frobenius(8, x), 8 * verdict::kUndefined / 24);
}

// Randomly perturbed unit cubes (some inverted or badly shaped), one hex each.
void random_hexes(size_t count, unsigned seed, double noise, std::vector<Vec3>& nodes,
                  std::vector<Hex>& hexes) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-noise, noise);
  const std::vector<Vec3> cube = unit_cube();
  for (size_t h = 0; h < count; ++h) {
    Hex hex;
    for (size_t c = 0; c < 8; ++c) {
      hex[c] = static_cast<Index>(nodes.size());
      nodes.push_back(cube[c] + Vec3(u(rng), u(rng), u(rng)));
    }
    hexes.push_back(hex);
  }
}

// compute_hex_quality (in parallel) equals vtkMeshQuality, one metric at a
// time as that filter works, on the same hexes; the size metrics with the
// filter's own mean volume. The exceptions are VTK 9.1's documented defects:
// the edge ratio (femesh sees all 12 edges) and the aspect Frobenius of a hex
// with a folded corner (femesh's 1e30, Verdict's 1e30 / 3 or / 24).
TEST(QualityHex, MatchesVtkMeshQualityOnRandomHexes) {
  std::vector<Vec3> nodes;
  std::vector<Hex> hexes;
  random_hexes(20000, 42, 0.35, nodes, hexes);
  const HexQuality q = compute_hex_quality(nodes, hexes);
  const auto grid = test::vtk_hex_grid(nodes, hexes);
  size_t num_invalid = 0, num_vtk_edge_ratio_too_small = 0, num_aspect_differ = 0;
  for (size_t h = 0; h < hexes.size(); ++h) num_invalid += q.valid(h) ? 0 : 1;
  for (HexMetric m : kHexMetrics) {
    const std::vector<double> vtk = test::vtk_mesh_quality(grid, m);
    ASSERT_EQ(vtk.size(), hexes.size());
    const bool size_metric = metric_info(m).size_dependent;
    for (size_t h = 0; h < hexes.size(); ++h) {
      const double ours = q[m][h], theirs = vtk[h];
      if (m == HexMetric::edge_ratio) {
        ASSERT_LE(theirs, ours) << h;
        num_vtk_edge_ratio_too_small += theirs < ours ? 1 : 0;
        continue;
      }
      if ((m == HexMetric::max_aspect_frobenius || m == HexMetric::condition ||
           m == HexMetric::mean_aspect_frobenius) &&
          ours == verdict::kUndefined) {
        ASSERT_LE(q.min_corner_det[h], verdict::kMin) << h;
        ASSERT_GT(theirs, 1e27) << h;  // DBL_MAX / 3 or a sum with it / 24
        ++num_aspect_differ;
        continue;
      }
      // Verdict recovers the mean volume as pow(V, 0.33333333333)^3.
      const double tol = size_metric ? 1e-9 : 1e-11;
      ASSERT_LE(std::abs(ours - theirs), tol * std::max(1.0, std::abs(theirs)))
          << metric_name(m) << " hex " << h << ": femesh " << ours << ", vtkMeshQuality " << theirs;
    }
  }
  // The noise is large enough that the sample has invalid hexes too.
  EXPECT_GT(num_invalid, 0u);
  EXPECT_LT(num_invalid, hexes.size() / 2);
  EXPECT_GT(num_vtk_edge_ratio_too_small, 0u);
  EXPECT_GT(num_aspect_differ, 0u);
}

// The edge ratio by its definition, longest over shortest of the 12 edges.
TEST(QualityHex, EdgeRatioIsOverAllTwelveEdges) {
  std::vector<Vec3> nodes;
  std::vector<Hex> hexes;
  random_hexes(2000, 5, 0.35, nodes, hexes);
  const HexQuality q = compute_hex_quality(nodes, hexes);
  for (size_t h = 0; h < hexes.size(); ++h) {
    double shortest = INFINITY, longest = 0;
    for (const auto& e : kEdgeCorners) {
      const double l = (nodes[static_cast<size_t>(hexes[h][static_cast<size_t>(e[1])])] -
                        nodes[static_cast<size_t>(hexes[h][static_cast<size_t>(e[0])])])
                           .norm();
      shortest = std::min(shortest, l);
      longest = std::max(longest, l);
    }
    ASSERT_NEAR(q[HexMetric::edge_ratio][h], longest / shortest, 1e-12 * longest / shortest);
  }
}

// The same values at any thread count (and so the same mean volume).
TEST(QualityHex, IsTheSameAtOneAndTwoThreads) {
  std::vector<Vec3> nodes;
  std::vector<Hex> hexes;
  random_hexes(30000, 9, 0.3, nodes, hexes);
  HexQuality one, two;
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 1);
    one = compute_hex_quality(nodes, hexes);
  }
  {
    tbb::global_control c(tbb::global_control::max_allowed_parallelism, 2);
    two = compute_hex_quality(nodes, hexes);
  }
  EXPECT_EQ(one.reference_volume, two.reference_volume);
  for (size_t m = 0; m < kHexMetrics.size(); ++m) EXPECT_EQ(one.values[m], two.values[m]);
  EXPECT_EQ(one.min_jacobian_bound, two.min_jacobian_bound);
}

TEST(QualityHex, ReferenceVolumeCanBeGiven) {
  const std::vector<Vec3> nodes = parallelepiped(2 * Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ());
  const HexQuality own = compute_hex_quality(nodes, {kFirstHex});
  EXPECT_DOUBLE_EQ(own.reference_volume, 2.0);
  EXPECT_DOUBLE_EQ(value(own, HexMetric::relative_size_squared), 1.0);
  const HexQuality given = compute_hex_quality(nodes, {kFirstHex}, {.reference_volume = 4.0});
  EXPECT_DOUBLE_EQ(given.reference_volume, 4.0);
  EXPECT_DOUBLE_EQ(value(given, HexMetric::relative_size_squared), 0.25);
}

// min_corner_det equals 8 det J of the trilinear map at the corners
// (J = sum_i x_i grad N_i, N_i = (1 + r r_i)(1 + s s_i)(1 + t t_i) / 8).
TEST(QualityHex, MinCornerDetEqualsTrilinearJacobianAtCorners) {
  std::vector<Vec3> nodes;
  std::vector<Hex> hexes;
  random_hexes(500, 7, 0.3, nodes, hexes);
  const HexQuality q = compute_hex_quality(nodes, hexes);
  const double rst[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                            {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
  for (size_t h = 0; h < hexes.size(); ++h) {
    double smallest = INFINITY;
    for (const auto& at : rst) {
      Mat3 J = Mat3::Zero();
      for (size_t i = 0; i < 8; ++i) {
        const Vec3 grad((rst[i][0]) * (1 + at[1] * rst[i][1]) * (1 + at[2] * rst[i][2]) / 8,
                        (1 + at[0] * rst[i][0]) * (rst[i][1]) * (1 + at[2] * rst[i][2]) / 8,
                        (1 + at[0] * rst[i][0]) * (1 + at[1] * rst[i][1]) * (rst[i][2]) / 8);
        J += nodes[static_cast<size_t>(hexes[h][i])] * grad.transpose();
      }
      smallest = std::min(smallest, 8 * J.determinant());
    }
    ASSERT_NEAR(q.min_corner_det[h], smallest, 1e-12) << h;
  }
}

}  // namespace
}  // namespace femesh

// Tests of compute_hex_quality / summarize_quality / to_json against values
// computed by hand and against vtkMeshQuality.
#include "femesh/quality/hex_quality.hpp"

#include <gtest/gtest.h>
#include <vtkHexahedron.h>
#include <vtkMeshQuality.h>
#include <vtkNew.h>
#include <vtkPoints.h>

#include <cmath>
#include <numbers>
#include <random>

#include "femesh/core/error.hpp"
#include "femesh/quality/verdict_api.hpp"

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
  EXPECT_EQ(summarize_quality(q).num_nonpositive_jacobian, 0);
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
  const QualitySummary s = summarize_quality(q);
  EXPECT_EQ(s.num_nonpositive_jacobian, 1);
  EXPECT_EQ(s.num_scaled_jacobian_below_0_2, 1);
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
}

TEST(QualityHex, EmptyMeshHasEmptySummary) {
  const HexQuality q = compute_hex_quality({}, {});
  EXPECT_TRUE(q.min_corner_det.empty());
  const QualitySummary s = summarize_quality(q);
  EXPECT_EQ(s.num_hexes, 0);
  EXPECT_EQ(s.num_nonpositive_jacobian, 0);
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
  for (HexMetric m : kHexMetrics) {
    const nlohmann::json& mj = j["metrics"][std::string(metric_name(m))];
    ASSERT_TRUE(mj.is_object()) << metric_name(m);
    EXPECT_DOUBLE_EQ(mj["min"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(mj["mean"].get<double>(), 1.0);
    EXPECT_DOUBLE_EQ(mj["max"].get<double>(), 1.0);
  }
  EXPECT_DOUBLE_EQ(j["metrics"]["min_corner_det"]["min"].get<double>(), 1.0);
}

// Verdict's (VTK 9.1) edge numbering: 0-1, 1-2, 2-3, 3-0, 4-5, 5-6, 6-7, 7-4,
// then 0-4, 1-5, 2-6, 3-7.
constexpr int kEdgeCorners[12][2] = {{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6},
                                     {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}};

Vec3 cell_point(vtkHexahedron* cell, int c) {
  double p[3];
  cell->GetPoints()->GetPoint(c, p);
  return Vec3(p[0], p[1], p[2]);
}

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

// compute_hex_quality (Verdict called directly, in parallel) equals
// vtkMeshQuality's per-cell functions on the same hexes.
TEST(QualityHex, MatchesVtkMeshQualityOnRandomHexes) {
  std::vector<Vec3> nodes;
  std::vector<Hex> hexes;
  random_hexes(20000, 42, 0.35, nodes, hexes);
  const HexQuality q = compute_hex_quality(nodes, hexes);

  vtkNew<vtkHexahedron> cell;
  size_t num_invalid = 0, num_vtk_edge_ratio_too_small = 0;
  for (size_t h = 0; h < hexes.size(); ++h) {
    for (int c = 0; c < 8; ++c) {
      const Vec3& p = nodes[static_cast<size_t>(hexes[h][static_cast<size_t>(c)])];
      cell->GetPoints()->SetPoint(c, p[0], p[1], p[2]);
      cell->GetPointIds()->SetId(c, c);
    }
    ASSERT_DOUBLE_EQ(q[HexMetric::volume][h], vtkMeshQuality::HexVolume(cell)) << h;
    ASSERT_DOUBLE_EQ(q[HexMetric::jacobian][h], vtkMeshQuality::HexJacobian(cell)) << h;
    ASSERT_DOUBLE_EQ(q[HexMetric::scaled_jacobian][h], vtkMeshQuality::HexScaledJacobian(cell))
        << h;
    // VTK 9.1's edge ratio takes the longest of edges 0..5 only (a Verdict bug
    // femesh does not copy); the shortest is over all 12 as in femesh.
    double shortest = INFINITY, longest_of_all = 0, longest_of_first_six = 0;
    for (size_t e = 0; e < 12; ++e) {
      const double l = (cell_point(cell, kEdgeCorners[e][1]) - cell_point(cell, kEdgeCorners[e][0]))
                           .squaredNorm();
      shortest = std::min(shortest, l);
      longest_of_all = std::max(longest_of_all, l);
      if (e < 6) longest_of_first_six = std::max(longest_of_first_six, l);
    }
    ASSERT_DOUBLE_EQ(q[HexMetric::edge_ratio][h], std::sqrt(longest_of_all / shortest)) << h;
    ASSERT_DOUBLE_EQ(vtkMeshQuality::HexEdgeRatio(cell), std::sqrt(longest_of_first_six / shortest))
        << h;
    if (longest_of_first_six < longest_of_all) ++num_vtk_edge_ratio_too_small;
    ASSERT_DOUBLE_EQ(q[HexMetric::max_aspect_frobenius][h],
                     vtkMeshQuality::HexMaxAspectFrobenius(cell))
        << h;
    ASSERT_DOUBLE_EQ(q[HexMetric::mean_aspect_frobenius][h],
                     vtkMeshQuality::HexMedAspectFrobenius(cell))
        << h;
    if (q.min_corner_det[h] <= 0) ++num_invalid;
  }
  // The noise is large enough that the sample has invalid hexes too.
  EXPECT_GT(num_invalid, 0u);
  EXPECT_LT(num_invalid, hexes.size() / 2);
  EXPECT_GT(num_vtk_edge_ratio_too_small, 0u);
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

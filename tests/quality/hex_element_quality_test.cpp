// Tests of hex_element_quality: every metric by hand on a unit cube, a sheared
// parallelepiped, a collapsed and an inverted hex (from the definitions of the
// Verdict manual, not from Verdict's output), then against Verdict's own
// functions on random hexes, where they must agree except for the three
// documented defects of VTK 9.1's code (and its NaN distortion of a hex of
// volume 0).
#include "femesh/quality/hex_element_quality.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>
#include <string>

#include "femesh/quality/verdict_api.hpp"

namespace femesh {
namespace {

constexpr double kU = verdict::kUndefined;

HexCorners parallelepiped(const Vec3& a, const Vec3& b, const Vec3& c) {
  return {Vec3::Zero(), a, a + b, b, c, a + c, a + b + c, b + c};
}

HexCorners unit_cube() { return parallelepiped(Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()); }

// Verdict's function of metric m on corners x (Verdict's C API is not const).
double verdict_value(HexMetric m, const HexCorners& x) {
  double c[8][3];
  for (int n = 0; n < 8; ++n)
    for (int d = 0; d < 3; ++d) c[n][d] = x[static_cast<size_t>(n)][d];
  return verdict::hex_function(m)(8, c);
}

void expect_metric(const HexElementQuality& q, HexMetric m, double expected, double tol = 1e-12) {
  if (std::abs(expected) >= kU) {
    EXPECT_EQ(q[m], expected) << metric_name(m);
  } else {
    EXPECT_NEAR(q[m], expected, tol * std::max(1.0, std::abs(expected))) << metric_name(m);
  }
}

TEST(QualityHexElement, UnitCubeHasTheManualsValues) {
  const HexElementQuality q = hex_element_quality(unit_cube(), 1.0);
  for (const HexMetricInfo& info : kHexMetricInfo) {
    SCOPED_TRACE(std::string(info.name));
    expect_metric(q, info.metric, info.unit_cube);
    EXPECT_TRUE(info.full.contains(q[info.metric]));
    EXPECT_TRUE(info.normal.contains(q[info.metric]));
    if (info.has_acceptable) EXPECT_TRUE(info.acceptable.contains(q[info.metric]));
  }
  // By hand: every corner matrix is I.
  expect_metric(q, HexMetric::volume, 1.0);
  expect_metric(q, HexMetric::scaled_jacobian, 1.0);
  expect_metric(q, HexMetric::oddy, 0.0);
  expect_metric(q, HexMetric::skew, 0.0);
  expect_metric(q, HexMetric::taper, 0.0);
  expect_metric(q, HexMetric::dimension, 1.0 / std::sqrt(3.0));  // 1 / sqrt(tr (A^T A)^-1)
  EXPECT_DOUBLE_EQ(q.min_corner_det, 1.0);
  EXPECT_DOUBLE_EQ(q.min_jacobian_bound, 1.0);
}

TEST(QualityHexElement, SizeMetricsFollowTheReferenceVolume) {
  // A cube of side 2 (volume 8) against a mean volume of 2: D = 4, R = 1/16.
  const HexCorners x = parallelepiped(2 * Vec3::UnitX(), 2 * Vec3::UnitY(), 2 * Vec3::UnitZ());
  const HexElementQuality q = hex_element_quality(x, 2.0);
  expect_metric(q, HexMetric::relative_size_squared, 1.0 / 16.0);
  expect_metric(q, HexMetric::shape_and_size, 1.0 / 16.0);
  expect_metric(q, HexMetric::shear_and_size, 1.0 / 16.0);
  // Half the mean volume: D = 1/2 counts as 2.
  expect_metric(hex_element_quality(x, 16.0), HexMetric::relative_size_squared, 0.25);
  // No reference size: Verdict's 0.
  expect_metric(hex_element_quality(x, 0.0), HexMetric::relative_size_squared, 0.0);
}

// Unit edges a = x, b = y and an edge c of length L at angle theta to a, in
// the x-z plane. Every corner matrix is [a b c] up to the order and signs of
// its columns, the centre matrix is 4 [a b c], and with s = sin, k = cos:
//   det = L s, |A|^2 = 2 + L^2, |adj A|^2 = 1 + L^2 + L^2 s^2,
//   A^T A = [[1, 0, L k], [0, 1, 0], [L k, 0, L^2]],
//   diagonals |a + b + c|^2 = 2 + L^2 + 2 L k (twice), 2 + L^2 - 2 L k (twice),
//   tr (A^T A)^-1 = |adj A|^2 / det^2 (dimension = 1 / sqrt of it).
TEST(QualityHexElement, ShearedParallelepipedMatchesClosedForms) {
  const double L = 2.0;
  for (const double degrees : {90.0, 60.0, 45.0, 30.0, 10.0}) {
    SCOPED_TRACE(degrees);
    const double theta = degrees * std::numbers::pi / 180.0;
    const double s = std::sin(theta), k = std::cos(theta);
    const HexCorners x = parallelepiped(Vec3::UnitX(), Vec3::UnitY(), Vec3(L * k, 0, L * s));
    const double vbar = 1.5;
    const HexElementQuality q = hex_element_quality(x, vbar);
    const double det = L * s, frob2 = 2 + L * L, adj2 = 1 + L * L + L * L * s * s;
    const double kappa3 = std::sqrt(frob2 * adj2) / det / 3;
    const double shape = 3 * std::cbrt(det * det) / frob2;
    const double d = det / vbar, r = std::min(d, 1 / d) * std::min(d, 1 / d);
    const double gram2 = 1 + 1 + L * L * L * L + 2 * L * L * k * k;
    const double long_diagonal = std::sqrt(2 + L * L + 2 * L * k);
    const double short_diagonal = std::sqrt(2 + L * L - 2 * L * k);
    expect_metric(q, HexMetric::volume, det);
    expect_metric(q, HexMetric::jacobian, det);
    expect_metric(q, HexMetric::scaled_jacobian, s);
    expect_metric(q, HexMetric::edge_ratio, L);
    expect_metric(q, HexMetric::max_edge_ratio, L);
    expect_metric(q, HexMetric::max_aspect_frobenius, kappa3);
    expect_metric(q, HexMetric::mean_aspect_frobenius, kappa3);
    expect_metric(q, HexMetric::condition, kappa3);
    expect_metric(q, HexMetric::shape, shape);
    expect_metric(q, HexMetric::relative_size_squared, r);
    expect_metric(q, HexMetric::shape_and_size, r * shape);
    expect_metric(q, HexMetric::shear, s);
    expect_metric(q, HexMetric::shear_and_size, r * s);
    expect_metric(q, HexMetric::skew, std::abs(k));
    expect_metric(q, HexMetric::taper, 0.0);
    expect_metric(q, HexMetric::stretch, std::sqrt(3.0) * 1.0 / long_diagonal);
    expect_metric(q, HexMetric::diagonal, short_diagonal / long_diagonal);
    expect_metric(q, HexMetric::dimension, det / std::sqrt(adj2));
    expect_metric(q, HexMetric::oddy, (gram2 - frob2 * frob2 / 3) / std::pow(det, 4.0 / 3.0));
    expect_metric(q, HexMetric::distortion, 1.0);
    EXPECT_NEAR(q.min_corner_det, det, 1e-12);
    EXPECT_NEAR(q.min_jacobian_bound, det, 1e-12);  // det J is constant
  }
}

// The top face collapsed to its centre (a pyramid). By hand: the 4 bottom
// corners have det 1, the 4 top corners 0 (two zero-length edges);
// X1 = (2,0,0), X2 = (0,2,0), X3 = (0,0,4), X13 = (-2,0,0), X23 = (0,-2,0),
// X12 = 0; the 4 diagonals all have length sqrt(1.5).
TEST(QualityHexElement, CollapsedHexIsUndefinedWhereTheManualSays) {
  HexCorners x = unit_cube();
  for (size_t c = 4; c < 8; ++c) x[c] = Vec3(0.5, 0.5, 1.0);
  const HexElementQuality q = hex_element_quality(x, 1.0);
  expect_metric(q, HexMetric::volume, 16.0 / 64.0);
  expect_metric(q, HexMetric::jacobian, 0.0);
  expect_metric(q, HexMetric::scaled_jacobian, kU);  // a zero-length edge
  expect_metric(q, HexMetric::edge_ratio, kU);
  expect_metric(q, HexMetric::max_edge_ratio, 2.0);
  expect_metric(q, HexMetric::max_aspect_frobenius, kU);  // a corner with det 0
  expect_metric(q, HexMetric::mean_aspect_frobenius, kU);
  expect_metric(q, HexMetric::condition, kU);
  expect_metric(q, HexMetric::shape, 0.0);
  expect_metric(q, HexMetric::relative_size_squared, 0.25);  // D = (4 * 1 + 4 * 0) / 8
  expect_metric(q, HexMetric::shape_and_size, 0.0);
  expect_metric(q, HexMetric::shear, 0.0);
  expect_metric(q, HexMetric::shear_and_size, 0.0);
  expect_metric(q, HexMetric::skew, 0.0);
  expect_metric(q, HexMetric::taper, 1.0);  // |X13| / min(|X1|, |X3|) = 2 / 2
  expect_metric(q, HexMetric::stretch, 0.0);
  expect_metric(q, HexMetric::diagonal, 1.0);
  expect_metric(q, HexMetric::oddy, kU);
  expect_metric(q, HexMetric::distortion, 0.0);  // the smallest det J is a corner's 0
  EXPECT_EQ(q.min_corner_det, 0.0);
  EXPECT_LE(q.min_jacobian_bound, 0.0);
}

// The unit cube mirrored in z: every corner matrix has det -1.
TEST(QualityHexElement, InvertedHex) {
  const HexCorners x = parallelepiped(Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitZ());
  const HexElementQuality q = hex_element_quality(x, 1.0);
  expect_metric(q, HexMetric::volume, -1.0);
  expect_metric(q, HexMetric::jacobian, -1.0);
  expect_metric(q, HexMetric::scaled_jacobian, -1.0);
  expect_metric(q, HexMetric::edge_ratio, 1.0);
  expect_metric(q, HexMetric::max_edge_ratio, 1.0);
  expect_metric(q, HexMetric::max_aspect_frobenius, kU);
  expect_metric(q, HexMetric::mean_aspect_frobenius, kU);
  expect_metric(q, HexMetric::condition, kU);
  expect_metric(q, HexMetric::shape, 0.0);
  expect_metric(q, HexMetric::relative_size_squared, 0.0);  // sum of determinants < 0
  expect_metric(q, HexMetric::shear, 0.0);
  expect_metric(q, HexMetric::skew, 0.0);
  expect_metric(q, HexMetric::taper, 0.0);
  expect_metric(q, HexMetric::stretch, 1.0);
  expect_metric(q, HexMetric::diagonal, 1.0);
  expect_metric(q, HexMetric::dimension, 1.0 / std::sqrt(3.0));
  expect_metric(q, HexMetric::oddy, kU);
  expect_metric(q, HexMetric::distortion, 1.0);  // min det J / volume = -1 / -1 (Verdict's)
  EXPECT_DOUBLE_EQ(q.min_corner_det, -1.0);
  EXPECT_DOUBLE_EQ(q.min_jacobian_bound, -1.0);
}

// Random hexes: perturbed cubes (some inverted), some with coincident or
// coplanar corners, some flat.
std::vector<HexCorners> random_hexes(size_t count, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.45, 0.45), scale(0.01, 100.0);
  std::uniform_int_distribution<int> corner(0, 7), kind(0, 9);
  std::vector<HexCorners> out;
  for (size_t h = 0; h < count; ++h) {
    HexCorners x = unit_cube();
    const double s = scale(rng);
    for (Vec3& p : x) p = s * (p + Vec3(u(rng), u(rng), u(rng)));
    const int k = kind(rng);
    if (k == 0) x[static_cast<size_t>(corner(rng))] = x[static_cast<size_t>(corner(rng))];
    if (k == 1)
      for (Vec3& p : x) p[2] = 0.0;  // flat
    out.push_back(x);
  }
  return out;
}

bool close(double a, double b, double tol) {
  if (a == b) return true;
  return std::abs(a - b) <= tol * std::max(1.0, std::abs(b));
}

// Every metric equals Verdict's function, single-threaded (Verdict's
// distortion and size metrics use global state), with the mean volume set to
// 1 in both (so that Verdict's pow(1, 0.333) is exact).
TEST(QualityHexElement, AgreesWithVerdictExceptItsDocumentedDefects) {
  vtkverdict__v_set_hex_size(1.0);
  size_t num_edge_ratio_differ = 0, num_aspect_differ = 0, num_zero_volume = 0, num_checked = 0;
  for (const HexCorners& x : random_hexes(20000, 1)) {
    const HexElementQuality q = hex_element_quality(x, 1.0);
    bool folded_corner = false;
    for (size_t c = 0; c < 8; ++c) {
      const auto& f = hex::kCornerFrames[c];
      const double det =
          (x[static_cast<size_t>(f[0])] - x[c])
              .dot(
                  (x[static_cast<size_t>(f[1])] - x[c]).cross(x[static_cast<size_t>(f[2])] - x[c]));
      folded_corner = folded_corner || det <= verdict::kMin;
    }
    for (HexMetric m : kHexMetrics) {
      const double v = verdict_value(m, x);
      switch (m) {
        case HexMetric::edge_ratio:
          // Verdict's maximum sees 6 edges: never more than femesh's.
          EXPECT_LE(v, q[m]) << metric_name(m);
          num_edge_ratio_differ += v != q[m] ? 1 : 0;
          continue;
        case HexMetric::max_aspect_frobenius:
        case HexMetric::condition:
        case HexMetric::mean_aspect_frobenius:
          if (folded_corner) {
            // Verdict divides its DBL_MAX by 3 or 24.
            EXPECT_EQ(q[m], kU) << metric_name(m);
            EXPECT_LT(v, kU) << metric_name(m);
            ++num_aspect_differ;
            continue;
          }
          break;
        case HexMetric::distortion:
          if (!std::isfinite(v)) {
            // A hex of volume 0: Verdict divides by it (NaN or inf), femesh says undefined.
            EXPECT_EQ(q[m], kU);
            ++num_zero_volume;
            continue;
          }
          break;
        default:
          break;
      }
      ASSERT_TRUE(close(q[m], v, 1e-11)) << metric_name(m) << ": femesh " << q[m] << ", Verdict "
                                         << v << " at hex " << num_checked;
    }
    ++num_checked;
  }
  // The sample does exercise the defects.
  EXPECT_GT(num_edge_ratio_differ, 1000u);
  EXPECT_GT(num_aspect_differ, 100u);
  EXPECT_GT(num_zero_volume, 100u);  // the flat ones
}

TEST(QualityHexElement, SizeMetricsAgreeWithVerdictAtAnyMeanVolume) {
  for (const double vbar : {0.37, 3.0, 250.0}) {
    vtkverdict__v_set_hex_size(vbar);
    for (const HexCorners& x : random_hexes(2000, 2)) {
      const HexElementQuality q = hex_element_quality(x, vbar);
      // Verdict recovers the volume as pow(vbar, 0.33333333333)^3: 1e-10 apart.
      for (HexMetric m : {HexMetric::relative_size_squared, HexMetric::shape_and_size,
                          HexMetric::shear_and_size}) {
        ASSERT_TRUE(close(q[m], verdict_value(m, x), 1e-9)) << metric_name(m) << " " << vbar;
      }
    }
  }
  vtkverdict__v_set_hex_size(0.0);
}

// The bound is jacobian_bernstein.hpp's, bit for bit, and a lower bound of
// det J (sampled on a 9^3 grid of the element).
TEST(QualityHexElement, BoundIsTheBernsteinMinimum) {
  for (const HexCorners& x : random_hexes(300, 4)) {
    const HexElementQuality q = hex_element_quality(x, 1.0);
    EXPECT_EQ(q.min_jacobian_bound, min_jacobian_bound(x));
    // The corner coefficients are the corner determinants (up to rounding).
    const double tol = 1e-12 * std::abs(q[HexMetric::volume]) + 1e-300;
    EXPECT_LE(q.min_jacobian_bound, q.min_corner_det + tol);
    const detail::HexEdges edges(x);
    for (int k = 0; k <= 8; ++k)
      for (int j = 0; j <= 8; ++j)
        for (int i = 0; i <= 8; ++i) {
          const double t[3] = {i / 8.0, j / 8.0, k / 8.0};
          Vec3 col[3];
          for (int a = 0; a < 3; ++a) {
            const double s = t[(a + 1) % 3], r = t[(a + 2) % 3];
            col[a] = (1 - s) * (1 - r) * edges.e[a][0][0] + s * (1 - r) * edges.e[a][1][0] +
                     (1 - s) * r * edges.e[a][0][1] + s * r * edges.e[a][1][1];
          }
          ASSERT_LE(q.min_jacobian_bound, col[0].dot(col[1].cross(col[2])) + tol);
        }
  }
}

TEST(QualityHexElement, VolumeAloneIsVerdicts) {
  for (const HexCorners& x : random_hexes(500, 3)) {
    EXPECT_EQ(hex_verdict_volume(x), hex_element_quality(x, 1.0)[HexMetric::volume]);
  }
}

}  // namespace
}  // namespace femesh

// Every Verdict metric of one hexahedron in one pass; see hex_element_quality.hpp.
//
// Notation of the Verdict manual (chapter 5): A_i the matrix of the three edges
// at corner i (hex::kCornerFrames, Verdict's column order), alpha_i = det A_i;
// X1, X2, X3 the principal axes (sums of the 4 edges along each direction),
// A_8 = [X1 X2 X3] the centre matrix; X12, X13, X23 the cross derivatives.
// Each metric is written as VTK 9.1's Verdict code evaluates it, with its
// thresholds (1e-30 is Verdict's zero), so that the tests can compare with
// Verdict itself; the three exceptions are listed in the header.
#include "femesh/quality/hex_element_quality.hpp"

#include <algorithm>
#include <cmath>

#include "femesh/core/hex_convention.hpp"

namespace femesh {
namespace {

constexpr double kMax = verdict::kMax;
constexpr double kMin = verdict::kMin;

// Verdict's last step of every metric: into [-DBL_MAX, DBL_MAX] (NaN stays NaN).
double clamp_verdict(double q) { return q > 0 ? std::min(q, kMax) : std::max(q, -kMax); }

// Verdict's safe_ratio: DBL_MAX unless the numerator is finite and the
// denominator at least 1e-30.
double safe_ratio(double numerator, double denominator) {
  return std::abs(numerator) <= kMax && std::abs(denominator) >= kMin ? numerator / denominator
                                                                      : kMax;
}

// What the centre's metrics need of its matrix A = [a b c] (the corners'
// terms are computed the same way, 8 at a time, in hex_element_quality).
struct MatrixTerms {
  double det;         // alpha = a . (b x c)
  double a2, b2, c2;  // squared column lengths
  double frobenius2;  // |A|^2
  double gram_norm2;  // |A^T A|^2
};

MatrixTerms matrix_terms(const Vec3& a, const Vec3& b, const Vec3& c) {
  MatrixTerms t;
  t.det = a.dot(b.cross(c));
  t.a2 = a.squaredNorm();
  t.b2 = b.squaredNorm();
  t.c2 = c.squaredNorm();
  t.frobenius2 = t.a2 + t.b2 + t.c2;
  const double g12 = a.dot(b), g13 = a.dot(c), g23 = b.dot(c);
  t.gram_norm2 =
      t.a2 * t.a2 + 2 * g12 * g12 + 2 * g13 * g13 + t.b2 * t.b2 + 2 * g23 * g23 + t.c2 * t.c2;
  return t;
}

// Oddy (|A^T A|^2 - |A|^4 / 3) / alpha^(4/3), cubed: (N / alpha)^3 / alpha,
// which keeps every power of a length in range. Shape and oddy need only the
// extreme corner, and cubing is monotonic, so one cube root per hex serves all
// corners instead of one per corner (std::pow or std::cbrt per corner cost
// more than the rest of the corner). Undefined (DBL_MAX) for alpha <= 1e-30;
// oddy_cubed returns 0 there and the caller marks the hex's oddy undefined.
bool oddy_undefined_at(const MatrixTerms& t) { return !(t.det > kMin); }

double oddy_cubed(const MatrixTerms& t) {
  if (oddy_undefined_at(t)) return 0.0;
  const double n = (t.gram_norm2 - t.frobenius2 * t.frobenius2 / 3.0) / t.det;
  return n * n * n / t.det;
}

bool has_short_column(const MatrixTerms& t) { return t.a2 <= kMin || t.b2 <= kMin || t.c2 <= kMin; }

// dV/dx_n of the exact volume of the trilinear hex (Flanagan & Belytschko's
// B matrix as in Verdict's v_hex_dimension): for node n, with its neighbours
// p = kVolumeGradientNodes[n], one Cartesian component from the other two
// coordinates y, z (cyclically: dV/dx from (y, z), dV/dy from (z, x), dV/dz
// from (x, y)).
constexpr int kVolumeGradientNodes[8][6] = {
    {1, 2, 3, 4, 5, 7}, {2, 3, 0, 5, 6, 4}, {3, 0, 1, 6, 7, 5}, {0, 1, 2, 7, 4, 6},
    {7, 6, 5, 0, 3, 1}, {4, 7, 6, 1, 0, 2}, {5, 4, 7, 2, 1, 3}, {6, 5, 4, 3, 2, 0}};

double volume_gradient(const double y[8], const double z[8], const int p[6]) {
  const double z24 = z[p[0]] - z[p[2]], z52 = z[p[3]] - z[p[0]], z45 = z[p[2]] - z[p[3]];
  return (y[p[0]] * (z[p[4]] - z[p[1]] - z45) + y[p[1]] * z24 +
          y[p[2]] * (z[p[1]] - z[p[5]] - z52) + y[p[3]] * (z[p[5]] - z[p[4]] - z24) +
          y[p[4]] * z52 + y[p[5]] * z45) /
         12.0;
}

// Verdict's dimension: sqrt(V^2 / (2 sum_n |dV/dx_n|^2)).
double dimension_of(const HexCorners& x) {
  double c[3][8];
  for (int n = 0; n < 8; ++n)
    for (int d = 0; d < 3; ++d) c[d][n] = x[static_cast<size_t>(n)][d];
  double volume = 0.0, gradient2 = 0.0;
  for (int n = 0; n < 8; ++n) {
    const double gx = volume_gradient(c[1], c[2], kVolumeGradientNodes[n]);
    const double gy = volume_gradient(c[2], c[0], kVolumeGradientNodes[n]);
    const double gz = volume_gradient(c[0], c[1], kVolumeGradientNodes[n]);
    volume += c[0][n] * gx;
    gradient2 += gx * gx + gy * gy + gz * gz;
  }
  // A hex collapsed to a point has no gradient: its length is 0 (Verdict: NaN).
  return gradient2 > 0.0 ? std::sqrt(0.5 * volume * volume / gradient2) : 0.0;
}

// det J on [0,1]^3 at the 27 points {0, 1/2, 1}^3 (index i + 3 j + 9 k), the
// values jacobian_bernstein.hpp turns into its coefficients. det J has degree
// 2 along each axis, so these 27 values determine it everywhere: the Gauss
// points' values follow by interpolation, cheaper than 8 more Jacobians.
JacobianCoefficients jacobian_lagrange_values(const HexCorners& x) {
  const detail::JacobianColumns columns(x);
  JacobianCoefficients f;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        f[static_cast<size_t>(i + 3 * j + 9 * k)] =
            columns.u(i, j, k).dot(columns.v(i, j, k).cross(columns.w(i, j, k)));
  return f;
}

// det J at the 2x2x2 Gauss points (1 -+ 1/sqrt 3) / 2 of [0,1]^3, from the 27
// values: the quadratic through t = 0, 1/2, 1 evaluated at both points, one
// axis at a time. Their sum / 8 is the exact volume (2-point Gauss integrates
// det J, of degree 2 per axis, exactly).
void gauss_determinants(const JacobianCoefficients& f, double det[8], double& volume) {
  // Lagrange weights of t = 0, 1/2, 1 at the two Gauss points.
  static const auto kWeights = [] {
    std::array<std::array<double, 3>, 2> w;
    for (int g = 0; g < 2; ++g) {
      const double t = 0.5 + (g == 0 ? -0.5 : 0.5) / std::sqrt(3.0);
      w[static_cast<size_t>(g)] = {2 * (t - 0.5) * (t - 1), -4 * t * (t - 1), 2 * t * (t - 0.5)};
    }
    return w;
  }();
  auto at = [](const std::array<double, 3>& w, double a, double b, double c) {
    return w[0] * a + w[1] * b + w[2] * c;
  };
  double along_i[2][3][3];  // [gi][j][k]
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j) {
      const double* line = &f[static_cast<size_t>(3 * j + 9 * k)];
      for (int g = 0; g < 2; ++g) along_i[g][j][k] = at(kWeights[g], line[0], line[1], line[2]);
    }
  double along_j[2][2][3];  // [gi][gj][k]
  for (int gi = 0; gi < 2; ++gi)
    for (int k = 0; k < 3; ++k)
      for (int g = 0; g < 2; ++g)
        along_j[gi][g][k] =
            at(kWeights[g], along_i[gi][0][k], along_i[gi][1][k], along_i[gi][2][k]);
  volume = 0.0;
  for (int gi = 0; gi < 2; ++gi)
    for (int gj = 0; gj < 2; ++gj)
      for (int g = 0; g < 2; ++g) {
        const double d =
            at(kWeights[g], along_j[gi][gj][0], along_j[gi][gj][1], along_j[gi][gj][2]);
        det[gi + 2 * gj + 4 * g] = d;
        volume += d;
      }
  volume /= 8.0;
}

struct PrincipalAxes {
  Vec3 x1, x2, x3, x12, x13, x23;
};

PrincipalAxes principal_axes(const HexCorners& p) {
  PrincipalAxes a;
  a.x1 = (p[1] - p[0]) + (p[2] - p[3]) + (p[5] - p[4]) + (p[6] - p[7]);
  a.x2 = (p[3] - p[0]) + (p[2] - p[1]) + (p[7] - p[4]) + (p[6] - p[5]);
  a.x3 = (p[4] - p[0]) + (p[5] - p[1]) + (p[6] - p[2]) + (p[7] - p[3]);
  a.x12 = (p[0] - p[1]) + (p[2] - p[3]) + (p[4] - p[5]) + (p[6] - p[7]);
  a.x13 = (p[0] - p[1]) + (p[3] - p[2]) + (p[5] - p[4]) + (p[6] - p[7]);
  a.x23 = (p[0] - p[3]) + (p[1] - p[2]) + (p[6] - p[5]) + (p[7] - p[4]);
  return a;
}

}  // namespace

HexSizeMetrics hex_size_metrics(double corner_det_sum, double shape, double shear,
                                double reference_volume) {
  // Verdict's D = sum alpha_i / (8 Vbar), then min(D, 1/D)^2.
  double relative_size = 0.0;
  if (reference_volume >= kMin && corner_det_sum > kMin) {
    const double d = corner_det_sum / (8.0 * reference_volume);
    const double tau = std::min(d, 1.0 / d);
    relative_size = tau * tau;
  }
  return {clamp_verdict(relative_size), clamp_verdict(relative_size * shape),
          clamp_verdict(relative_size * shear)};
}

double hex_verdict_volume(const HexCorners& x) {
  const PrincipalAxes a = principal_axes(x);
  return clamp_verdict(a.x1.dot(a.x2.cross(a.x3)) / 64.0);
}

HexElementQuality hex_element_quality(const HexCorners& x, double reference_volume) {
  HexElementQuality q;
  auto set = [&q](HexMetric m, double value) { q.values[index_of(m)] = clamp_verdict(value); };

  // The 8 corners, as structure of arrays: the compiler vectorizes the loop of
  // terms (two corners per SSE2 instruction), 10 % faster than one corner at
  // a time. Each term is computed for every corner and the undefined ones are
  // selected away afterwards.
  double col[3][3][8];  // col[column][coordinate][corner]
  for (size_t c = 0; c < 8; ++c) {
    const auto& f = hex::kCornerFrames[c];
    for (size_t k = 0; k < 3; ++k) {
      const Vec3 e = x[static_cast<size_t>(f[k])] - x[c];
      for (int d = 0; d < 3; ++d) col[k][d][c] = e[d];
    }
  }
  double det[8], a2[8], b2[8], c2[8], frob2[8], adj2[8], gram2[8];
  for (int c = 0; c < 8; ++c) {
    const double ax = col[0][0][c], ay = col[0][1][c], az = col[0][2][c];
    const double bx = col[1][0][c], by = col[1][1][c], bz = col[1][2][c];
    const double cx = col[2][0][c], cy = col[2][1][c], cz = col[2][2][c];
    const double bcx = by * cz - bz * cy, bcy = bz * cx - bx * cz, bcz = bx * cy - by * cx;
    const double abx = ay * bz - az * by, aby = az * bx - ax * bz, abz = ax * by - ay * bx;
    const double cax = cy * az - cz * ay, cay = cz * ax - cx * az, caz = cx * ay - cy * ax;
    det[c] = ax * bcx + ay * bcy + az * bcz;
    a2[c] = ax * ax + ay * ay + az * az;
    b2[c] = bx * bx + by * by + bz * bz;
    c2[c] = cx * cx + cy * cy + cz * cz;
    frob2[c] = a2[c] + b2[c] + c2[c];
    adj2[c] = (abx * abx + aby * aby + abz * abz) + (bcx * bcx + bcy * bcy + bcz * bcz) +
              (cax * cax + cay * cay + caz * caz);
    const double g12 = ax * bx + ay * by + az * bz, g13 = ax * cx + ay * cy + az * cz,
                 g23 = bx * cx + by * cy + bz * cz;
    gram2[c] = a2[c] * a2[c] + 2 * g12 * g12 + 2 * g13 * g13 + b2[c] * b2[c] + 2 * g23 * g23 +
               c2[c] * c2[c];
  }
  // kappa = |A| |adj A| / alpha (DBL_MAX for alpha <= 1e-30), the scaled
  // Jacobian, oddy cubed as oddy_cubed, and shape cubed / 27 = alpha^2 / |A|^6.
  double kappa[8], scaled[8], oddy3[8], shape3[8];
  for (int c = 0; c < 8; ++c) {
    const bool proper = det[c] > kMin;
    const double k = std::sqrt(frob2[c] * adj2[c]) / det[c];
    kappa[c] = proper ? k : kMax;
    scaled[c] = det[c] / std::sqrt(a2[c] * b2[c] * c2[c]);
    const double n = (gram2[c] - frob2[c] * frob2[c] / 3.0) / det[c];
    oddy3[c] = proper ? n * n * n / det[c] : 0.0;
    const double r = det[c] / frob2[c];
    shape3[c] = proper ? r * r / frob2[c] : 0.0;
  }
  double min_det = det[0], det_sum = 0.0;
  double max_kappa = 0.0, kappa_sum = 0.0, max_oddy3 = 0.0;
  double min_scaled = kMax, min_shape3 = 1.0 / 27.0, min_shear = 1.0;
  // Verdict's shape is 0 once a corner has alpha <= 1e-30, its shear once one
  // has alpha < 1e-30 or an edge of squared length <= 1e-30.
  bool shape_zero = false, shear_zero = false, short_corner_edge = false, oddy_undefined = false;
  for (int c = 0; c < 8; ++c) {
    min_det = std::min(min_det, det[c]);
    det_sum += det[c];
    max_kappa = std::max(max_kappa, kappa[c]);
    kappa_sum += kappa[c];
    max_oddy3 = std::max(max_oddy3, oddy3[c]);
    const bool proper = det[c] > kMin;
    oddy_undefined = oddy_undefined || !proper;
    shape_zero = shape_zero || !proper;
    if (proper) min_shape3 = std::min(min_shape3, shape3[c]);
    short_corner_edge = short_corner_edge || a2[c] <= kMin || b2[c] <= kMin || c2[c] <= kMin;
    min_scaled = std::min(min_scaled, scaled[c]);
    shear_zero = shear_zero || det[c] < kMin;
    min_shear = std::min(min_shear, scaled[c]);
  }
  shear_zero = shear_zero || short_corner_edge;
  q.min_corner_det = min_det;

  // The centre.
  const PrincipalAxes axes = principal_axes(x);
  const MatrixTerms centre = matrix_terms(axes.x1, axes.x2, axes.x3);
  set(HexMetric::volume, centre.det / 64.0);
  set(HexMetric::jacobian, std::min(centre.det / 64.0, min_det));
  if (short_corner_edge || has_short_column(centre)) {
    set(HexMetric::scaled_jacobian, kMax);
  } else {
    set(HexMetric::scaled_jacobian,
        std::min(min_scaled, centre.det / std::sqrt(centre.a2 * centre.b2 * centre.c2)));
  }
  oddy_undefined = oddy_undefined || oddy_undefined_at(centre);
  set(HexMetric::oddy, oddy_undefined ? kMax : std::cbrt(std::max(max_oddy3, oddy_cubed(centre))));

  // Aspect Frobenius and condition: 1e30 as soon as one corner is not proper.
  const bool kappa_undefined = max_kappa >= kMax;
  set(HexMetric::max_aspect_frobenius, kappa_undefined ? kMax : max_kappa / 3.0);
  set(HexMetric::condition, kappa_undefined ? kMax : max_kappa / 3.0);
  set(HexMetric::mean_aspect_frobenius, kappa_undefined ? kMax : kappa_sum / 24.0);

  const double min_shape = 3.0 * std::cbrt(min_shape3);  // Verdict's initial 1 is 1/27 cubed
  const double shape = shape_zero || min_shape <= kMin ? 0.0 : min_shape;
  const double shear = shear_zero || min_shear <= kMin ? 0.0 : min_shear;
  set(HexMetric::shape, shape);
  set(HexMetric::shear, shear);

  q.corner_det_sum = det_sum;
  const HexSizeMetrics size = hex_size_metrics(det_sum, shape, shear, reference_volume);
  q.values[index_of(HexMetric::relative_size_squared)] = size.relative_size_squared;
  q.values[index_of(HexMetric::shape_and_size)] = size.shape_and_size;
  q.values[index_of(HexMetric::shear_and_size)] = size.shear_and_size;

  // Principal axes: max edge ratio, skew, taper.
  const double l1 = axes.x1.norm(), l2 = axes.x2.norm(), l3 = axes.x3.norm();
  set(HexMetric::max_edge_ratio, std::max({safe_ratio(std::max(l1, l2), std::min(l1, l2)),
                                           safe_ratio(std::max(l1, l3), std::min(l1, l3)),
                                           safe_ratio(std::max(l2, l3), std::min(l2, l3))}));
  if (l1 <= kMin || l2 <= kMin || l3 <= kMin) {
    set(HexMetric::skew, kMax);
  } else {
    const Vec3 u1 = axes.x1 / l1, u2 = axes.x2 / l2, u3 = axes.x3 / l3;
    set(HexMetric::skew,
        std::max({std::abs(u1.dot(u2)), std::abs(u1.dot(u3)), std::abs(u2.dot(u3))}));
  }
  set(HexMetric::taper, std::max({std::abs(safe_ratio(axes.x12.norm(), std::min(l1, l2))),
                                  std::abs(safe_ratio(axes.x13.norm(), std::min(l1, l3))),
                                  std::abs(safe_ratio(axes.x23.norm(), std::min(l2, l3)))}));

  // The 12 edges and the 4 diagonals.
  double shortest2 = kMax, longest2 = 0.0;
  for (const auto& e : hex::kEdges) {
    const double l = (x[static_cast<size_t>(e[1])] - x[static_cast<size_t>(e[0])]).squaredNorm();
    shortest2 = std::min(shortest2, l);
    longest2 = std::max(longest2, l);
  }
  set(HexMetric::edge_ratio, shortest2 < kMin ? kMax : std::sqrt(longest2 / shortest2));
  const double diagonals[4] = {(x[6] - x[0]).norm(), (x[4] - x[2]).norm(), (x[7] - x[1]).norm(),
                               (x[5] - x[3]).norm()};
  const double min_diagonal = *std::min_element(diagonals, diagonals + 4);
  const double max_diagonal = *std::max_element(diagonals, diagonals + 4);
  set(HexMetric::stretch, std::sqrt(3.0) * safe_ratio(std::sqrt(shortest2), max_diagonal));
  set(HexMetric::diagonal, safe_ratio(min_diagonal, max_diagonal));

  set(HexMetric::dimension, dimension_of(x));

  // det J everywhere: the Bernstein bound, and the distortion's minimum over
  // the Gauss points and corners over the volume.
  const JacobianCoefficients lagrange = jacobian_lagrange_values(x);
  double gauss[8], volume;
  gauss_determinants(lagrange, gauss, volume);
  const double min_jacobian = std::min(min_det, *std::min_element(gauss, gauss + 8));
  set(HexMetric::distortion,
      std::abs(volume) < kMin || !std::isfinite(volume) ? kMax : min_jacobian / volume);

  JacobianCoefficients bernstein = lagrange;
  detail::lagrange_to_bernstein(bernstein);  // as jacobian_bernstein(x) does
  q.min_jacobian_bound = *std::min_element(bernstein.begin(), bernstein.end());
  return q;
}

}  // namespace femesh

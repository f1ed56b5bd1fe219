// The voxels whose centres lie inside one hexahedron, exactly: a centre of
// the element's index-space bounding box is inside iff its natural
// coordinates (the inverse of the trilinear map, hex_trilinear_map.hpp) lie
// in [-1, 1]^3 within kVoxelInsideSlack (so a centre on a shared face counts
// for both elements). The answer is the one of the old call on every centre
// (HexTrilinearMap::inverse, Newton from the affine guess to |step| < 1e-10,
// then |xi| <= 1 + slack), except possibly for centres within ~1e-9 of a
// face, or where that Newton misses the root of a centre inside (never seen
// in voxel_inside_test.cpp), at a fraction of the cost, by two means.
//
// 1. Rows by their boundary crossings. Let C = [-1, 1]^3 and F the map. If
//    det J != 0 on all of C (certified by the 27 Bernstein coefficients of
//    det J, a triquadratic polynomial, all of one sign), then
//    (a) the boundary of F(C) lies in F(dC), the 6 bilinear face patches: a
//        point F(y) with y inside C is inside F(C), F being a local
//        diffeomorphism there; so along a line, "in F(C)" changes only
//        where the line meets a face patch;
//    (b) where the line crosses a patch transversally at a point F(y), y in
//        the open face, F(C) holds the line on one side of the crossing
//        (F maps a half-ball around y onto one side of the patch).
//    A row of voxel centres, the line (t, j, k), meets each patch where a 2D
//    inverse bilinear problem has a root (a quadratic, solved in closed
//    form). If every root is clear of the patch's edges, clearly transversal
//    and clearly real or complex (beyond bounds on its rounding error), the
//    crossings are all found; with none the row is outside (it is outside
//    far away, by (a)), with exactly two, t1 < t2, the row is inside on
//    (t1, t2) and outside elsewhere (by (a) and (b)). Centres within a small
//    distance of t1 or t2, rows with any doubt or another number of
//    crossings, and elements not certified go to 2.
//    Not used: that a row meets a valid hex in one interval, which does not
//    hold. A valid trilinear hex need not be convex: twist a square prism
//    of half-width w, its end sections rotated by -22.5 and +22.5 degrees
//    about the axis. The middle section is the unrotated square shrunk to a
//    half-width of w cos 22.5 = 0.92 w, while the end sections reach
//    w / cos 22.5 = 1.08 w in the same direction; so a line parallel to the
//    axis at distance w, through the middle of a face, is inside near both
//    ends and outside in the middle (4 crossings; voxel_inside_test.cpp).
//
// 2. Newton per centre that decides, not converges: a centre outside the
//    hull of the corners is outside; else Newton from the old call's first
//    guess (the affine inverse), stopped as soon as a rigorous bound on the
//    iterate's distance to the limit (Kantorovich) is smaller than its
//    distance to the boundary of the slackened cube; so the limit, and hence
//    the answer, is the old call's. A hand-written 3x3 solve. Centres the
//    bound cannot decide (within ~1e-10 of the slackened face, a singular
//    Jacobian, divergence, 30 steps) get exactly the old call.
//    (Not a warm start from the neighbour's xi along the row: away from the
//    cube the trilinear map folds, and a root tracked from voxel to voxel
//    can be a spurious branch that stays outside while the old call's root
//    enters the cube.)
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "femesh/core/types.hpp"
#include "femesh/image/hex_trilinear_map.hpp"

namespace femesh {

// Natural-coordinate slack of "inside": |xi| <= 1 + kVoxelInsideSlack.
inline constexpr double kVoxelInsideSlack = 1e-9;

// Voxel indices, inclusive; empty if lo > hi on an axis.
struct IndexBox {
  std::array<Index, 3> lo, hi;
  bool empty() const { return lo[0] > hi[0] || lo[1] > hi[1] || lo[2] > hi[2]; }
};

// The voxel centres within the bounding box of the corners x (index space,
// +-1e-9), clipped to an image of `dims` voxels.
inline IndexBox voxel_range(const std::array<Vec3, 8>& x, const std::array<Index, 3>& dims) {
  Vec3 mn = x[0], mx = x[0];
  for (const Vec3& p : x) {
    mn = mn.cwiseMin(p);
    mx = mx.cwiseMax(p);
  }
  IndexBox b;
  for (int a = 0; a < 3; ++a) {
    b.lo[a] = std::max<Index>(0, static_cast<Index>(std::ceil(mn[a] - 1e-9)));
    b.hi[a] = std::min<Index>(dims[a] - 1, static_cast<Index>(std::floor(mx[a] + 1e-9)));
  }
  return b;
}

// Work counters of a scan (for tests and tuning).
struct VoxelScanStats {
  std::int64_t voxels = 0;         // centres of the bounding box
  std::int64_t newton_voxels = 0;  // of which classified by Newton (2.)
  std::int64_t evaluations = 0;    // Newton steps (map + Jacobian + solve)
  std::int64_t fallbacks = 0;      // centres left to HexTrilinearMap::inverse
  std::int64_t rows = 0;           // rows of the bounding box
  std::int64_t crossing_rows = 0;  // of which classified by crossings (1.)
  std::int64_t certified = 0;      // elements with det J != 0 certified
  std::int64_t elements = 0;
};

namespace detail {

// 2. Newton from the affine guess, decided as soon as the bound allows.
class HexNewtonClassifier {
 public:
  explicit HexNewtonClassifier(const HexTrilinearMap& map) : map_(map) {
    const auto& c = map.coefficients();
    for (int t = 0; t < 8; ++t)
      for (int d = 0; d < 3; ++d) c_[t][d] = c[t][d];
    // Lipschitz constant of the Jacobian in the max norm on |xi|_inf <= R:
    // L(R) <= lip_a_ + R lip_b_. Row d of J(x) - J(y), with |x - y| <= delta
    // and |x|, |y| <= R (so |b c - b' c'| <= 2 R delta):
    //   (db c4 + dc c6 + d(bc) c7, da c4 + dc c5 + d(ac) c7, db c5 + da c6 + d(ab) c7)_d
    // has an absolute row sum <= delta (2|c4| + 2|c5| + 2|c6| + 6 R |c7|)_d.
    for (int d = 0; d < 3; ++d) {
      lip_a_ = std::max(lip_a_, 2 * (std::abs(c_[4][d]) + std::abs(c_[5][d]) + std::abs(c_[6][d])));
      lip_b_ = std::max(lip_b_, 6 * std::abs(c_[7][d]));
    }
    // The range of the affine guess (affine in the point) over the corners,
    // hence over their hull, which holds the element.
    if (map.affine_inverse_ok()) {
      for (int a = 0; a < 8; ++a) {
        const Vec3 corner((a & 1) ^ ((a >> 1) & 1) ? 1 : -1, (a & 2) ? 1 : -1, (a & 4) ? 1 : -1);
        const Vec3 g = map.affine_inverse() * (map.map(corner) - c[0]);
        for (int d = 0; d < 3; ++d) {
          guess_lo_[d] = std::min(guess_lo_[d], g[d]);
          guess_hi_[d] = std::max(guess_hi_[d], g[d]);
        }
      }
    }
  }

  bool inside(const double p[3], VoxelScanStats* stats) const {
    constexpr double kLimit = 1.0 + kVoxelInsideSlack;
    // A decision within kGuard of the limit is not trusted (rounding of the
    // residual and the solve, well below 1e-11 for coordinates of thousands
    // of voxels; the old call's own error at its last step < 1e-10): such
    // centres get the old call.
    constexpr double kGuard = 1e-10;
    constexpr double kTol = 1e-10;  // the old call's tolerance on the step
    constexpr int kMaxSteps = 30;
    if (stats != nullptr) ++stats->newton_voxels;
    if (!map_.affine_inverse_ok()) return false;  // as the old call
    double xi[3];
    {
      const Mat3& a = map_.affine_inverse();
      const double q[3] = {p[0] - c_[0][0], p[1] - c_[0][1], p[2] - c_[0][2]};
      for (int d = 0; d < 3; ++d) xi[d] = a(d, 0) * q[0] + a(d, 1) * q[1] + a(d, 2) * q[2];
    }
    // Outside the corners' hull: outside (the slackened element reaches
    // beyond the hull by ~1e-9 |J^-1 dx/dxi| in these units, far below this).
    constexpr double kHullMargin = 1e-6;
    for (int d = 0; d < 3; ++d) {
      if (xi[d] < guess_lo_[d] - kHullMargin || xi[d] > guess_hi_[d] + kHullMargin) return false;
    }
    for (int it = 0; it < kMaxSteps; ++it) {
      const double a = xi[0], b = xi[1], c = xi[2];
      const double ab = a * b, bc = b * c, ac = a * c, abc = ab * c;
      double r[3], j[3][3];
      for (int d = 0; d < 3; ++d) {
        r[d] = c_[0][d] + a * c_[1][d] + b * c_[2][d] + c * c_[3][d] + ab * c_[4][d] +
               bc * c_[5][d] + ac * c_[6][d] + abc * c_[7][d] - p[d];
        j[d][0] = c_[1][d] + b * c_[4][d] + c * c_[6][d] + bc * c_[7][d];
        j[d][1] = c_[2][d] + a * c_[4][d] + c * c_[5][d] + ac * c_[7][d];
        j[d][2] = c_[3][d] + b * c_[5][d] + a * c_[6][d] + ab * c_[7][d];
      }
      // J^-1 = adj(J) / det.
      const double m00 = j[1][1] * j[2][2] - j[1][2] * j[2][1];
      const double m01 = j[0][2] * j[2][1] - j[0][1] * j[2][2];
      const double m02 = j[0][1] * j[1][2] - j[0][2] * j[1][1];
      const double m10 = j[1][2] * j[2][0] - j[1][0] * j[2][2];
      const double m11 = j[0][0] * j[2][2] - j[0][2] * j[2][0];
      const double m12 = j[0][2] * j[1][0] - j[0][0] * j[1][2];
      const double m20 = j[1][0] * j[2][1] - j[1][1] * j[2][0];
      const double m21 = j[0][1] * j[2][0] - j[0][0] * j[2][1];
      const double m22 = j[0][0] * j[1][1] - j[0][1] * j[1][0];
      const double det = j[0][0] * m00 + j[0][1] * m10 + j[0][2] * m20;
      if (stats != nullptr) ++stats->evaluations;
      if (!(std::abs(det) > 0)) break;
      const double inv_det = 1.0 / det;
      const double s0 = (m00 * r[0] + m01 * r[1] + m02 * r[2]) * inv_det;
      const double s1 = (m10 * r[0] + m11 * r[1] + m12 * r[2]) * inv_det;
      const double s2 = (m20 * r[0] + m21 * r[1] + m22 * r[2]) * inv_det;
      const double eta = std::max({std::abs(s0), std::abs(s1), std::abs(s2)});
      const double x0_norm = std::max({std::abs(a), std::abs(b), std::abs(c)});
      xi[0] = a - s0;
      xi[1] = b - s1;
      xi[2] = c - s2;
      const double x1_norm = std::max({std::abs(xi[0]), std::abs(xi[1]), std::abs(xi[2])});
      if (!(x1_norm < 1e3)) break;  // diverging (or NaN), as the old call
      // The Newton-Kantorovich theorem (e.g. Ortega & Rheinboldt, Iterative
      // Solution of Nonlinear Equations in Several Variables, 12.6), in the
      // max norm: at x0 with the step s (eta = |s|), beta = |J(x0)^-1| and
      // L a Lipschitz constant of J on a convex set holding B(x0, 2 eta), if
      // h = beta L eta <= 1/2 then Newton from x0 converges to a root x*
      // with |x* - x_k| <= t* - t_k, t0 = 0, t1 = eta,
      // t* = (1 - q) / (beta L) = 2 eta / (1 + q), q = sqrt(1 - 2h); so
      // |x* - x1| <= eta (1 - q) / (1 + q) = 2 h eta / (1 + q)^2 <= 2 h eta.
      // L is taken on |xi| <= |x0| + 2 eta. The iterates from x0 are the old
      // call's (the same start and steps, up to rounding), so x* is its limit.
      const double beta =
          std::abs(inv_det) * std::max({std::abs(m00) + std::abs(m01) + std::abs(m02),
                                        std::abs(m10) + std::abs(m11) + std::abs(m12),
                                        std::abs(m20) + std::abs(m21) + std::abs(m22)});
      const double h = beta * (lip_a_ + (x0_norm + 2 * eta) * lip_b_) * eta;
      if (h <= 0.5) {
        const double err = 2 * h * eta;
        if (x1_norm + err <= kLimit - kGuard) return true;
        if (x1_norm - err > kLimit + kGuard) return false;
      }
      if (eta < kTol) break;  // converged within the guard band of the face
    }
    // Undecided: the old call.
    if (stats != nullptr) ++stats->fallbacks;
    Vec3 x;
    return map_.inverse(Vec3(p[0], p[1], p[2]), x) && x.cwiseAbs().maxCoeff() <= kLimit;
  }

 private:
  const HexTrilinearMap& map_;
  double c_[8][3];
  double lip_a_ = 0, lip_b_ = 0;
  double guess_lo_[3] = {HUGE_VAL, HUGE_VAL, HUGE_VAL};
  double guess_hi_[3] = {-HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
};

// det J != 0 on the closed cube, of one sign: det J is triquadratic (column
// a of J does not depend on xi_a, the other two are linear in it), so it is
// the tensor-product quadratic Bernstein form of its 27 coefficients, which
// are computed from its values at xi in {-1, 0, 1}^3 (per axis b0 = f(-1),
// b2 = f(1), b1 = 2 f(0) - (f(-1) + f(1)) / 2); the values lie in their
// convex hull. Sufficient, not necessary.
inline bool jacobian_certified_nonzero(const HexTrilinearMap& map) {
  // Column a of J at the 9 combinations of the other two coordinates in
  // {-1, 0, 1}: col0(eta, zeta), col1(xi, zeta), col2(xi, eta).
  const auto& cf = map.coefficients();
  Vec3 col[3][3][3];
  for (int q = 0; q < 3; ++q)
    for (int r = 0; r < 3; ++r) {
      const double s = q - 1.0, t = r - 1.0;
      col[0][q][r] = cf[1] + s * cf[4] + t * cf[6] + (s * t) * cf[7];  // eta = s, zeta = t
      col[1][q][r] = cf[2] + s * cf[4] + t * cf[5] + (s * t) * cf[7];  // xi = s, zeta = t
      col[2][q][r] = cf[3] + t * cf[5] + s * cf[6] + (s * t) * cf[7];  // xi = s, eta = t
    }
  double f[3][3][3];  // [zeta][eta][xi]
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) f[k][j][i] = col[0][j][k].dot(col[1][i][k].cross(col[2][i][j]));
  auto to_bernstein = [](double& lo, double& mid, double& hi) { mid = 2 * mid - 0.5 * (lo + hi); };
  for (int c = 0; c < 3; ++c)
    for (int b = 0; b < 3; ++b) to_bernstein(f[c][b][0], f[c][b][1], f[c][b][2]);
  for (int c = 0; c < 3; ++c)
    for (int a = 0; a < 3; ++a) to_bernstein(f[c][0][a], f[c][1][a], f[c][2][a]);
  for (int b = 0; b < 3; ++b)
    for (int a = 0; a < 3; ++a) to_bernstein(f[0][b][a], f[1][b][a], f[2][b][a]);
  double mn = f[0][0][0], mx = f[0][0][0];
  for (int c = 0; c < 3; ++c)
    for (int b = 0; b < 3; ++b)
      for (int a = 0; a < 3; ++a) {
        mn = std::min(mn, f[c][b][a]);
        mx = std::max(mx, f[c][b][a]);
      }
  // One sign beyond the rounding of the 27 determinants and the transform
  // (negative: an element mirrored in index space, e.g. by the image's axes).
  return mn > 1e-10 * mx || mx < 1e-10 * mn;
}

// 1. The crossings of rows (t, j, k) with the 6 face patches.
class HexRowCrossings {
 public:
  explicit HexRowCrossings(const std::array<Vec3, 8>& x) {
    // Each face's corners in cyclic order: P(u, v) = a + e u + f v + g u v,
    // u, v in [0, 1], through corners 0, 1, 2, 3 at (0,0), (1,0), (1,1), (0,1).
    static constexpr int kFaces[6][4] = {{0, 3, 7, 4}, {1, 2, 6, 5}, {0, 1, 5, 4},
                                         {3, 2, 6, 7}, {0, 1, 2, 3}, {4, 5, 6, 7}};
    double scale = 0;
    for (int f = 0; f < 6; ++f) {
      Patch& p = patch_[f];
      const Vec3 &c0 = x[kFaces[f][0]], &c1 = x[kFaces[f][1]], &c2 = x[kFaces[f][2]],
                 &c3 = x[kFaces[f][3]];
      p.a = c0;
      p.e = c1 - c0;
      p.f = c3 - c0;
      p.g = c0 - c1 + c2 - c3;
      // The bounding box, 1e-9 wider for rounding.
      p.lo = c0.cwiseMin(c1).cwiseMin(c2).cwiseMin(c3) - Vec3::Constant(1e-9);
      p.hi = c0.cwiseMax(c1).cwiseMax(c2).cwiseMax(c3) + Vec3::Constant(1e-9);
      for (int d = 0; d < 2; ++d) {
        p.e2[d] = p.e[d + 1];
        p.f2[d] = p.f[d + 1];
        p.g2[d] = p.g[d + 1];
      }
      p.scale = p.e.cwiseAbs().maxCoeff() + p.f.cwiseAbs().maxCoeff() + p.g.cwiseAbs().maxCoeff();
      scale = std::max(scale, p.scale);
    }
    // Centres closer than this (in voxels, along the row) to a crossing get
    // Newton: 5 times the sum of the crossing's error (<= scale (1e-6 +
    // 3e-10), solve()) and of the width of the slack band along the row
    // (1e-9 |dx/dxi| / sin(angle) <= 1e-6 scale, transversality >= 1e-3).
    margin_ = 1e-5 * (1.0 + scale);
  }

  double margin() const { return margin_; }

  // The crossings of the row (t, j, k), ascending in t[0..n); false if the
  // row is in doubt (see the top of the file).
  bool crossings(double j, double k, double t[2], int& n) const {
    constexpr double kGrazing2 = 1e-6;  // (sin of the angle line-patch)^2 below: doubt
    n = 0;
    for (const Patch& p : patch_) {
      // The patch lies in the hull of its corners.
      if (j < p.lo[1] || j > p.hi[1] || k < p.lo[2] || k > p.hi[2]) continue;
      // (y, z) of P(u, v) = (j, k), by eliminating u, or else v.
      const double h[2] = {j - p.a[1], k - p.a[2]};
      double u[2], v[2];
      int m = solve(p.e2, p.f2, p.g2, h, p.scale, u, v);
      if (m == kDegenerate) m = solve(p.f2, p.e2, p.g2, h, p.scale, v, u);
      if (m < 0) return false;
      for (int r = 0; r < m; ++r) {
        // Transversal: the normal's component along the row, of all of it.
        const Vec3 normal = (p.e + p.g * v[r]).cross(p.f + p.g * u[r]);
        if (!(normal[0] * normal[0] > kGrazing2 * normal.squaredNorm())) return false;
        if (n == 2) return false;  // more than two
        t[n++] = p.a[0] + p.e[0] * u[r] + p.f[0] * v[r] + p.g[0] * (u[r] * v[r]);
      }
    }
    if (n == 1) return false;
    if (n == 2 && t[0] > t[1]) std::swap(t[0], t[1]);
    return true;
  }

 private:
  struct Patch {
    Vec3 a, e, f, g, lo, hi;
    double e2[2], f2[2], g2[2];  // (y, z) of e, f, g
    double scale;                // |e| + |f| + |g|, max norm
  };
  static constexpr int kDoubt = -1, kDegenerate = -2;

  // The solutions (s, w) in [0, 1]^2 of h = E s + F w + G s w (2D), to
  // within 3e-10 in w and 1e-6 in s: their number, or kDoubt (a solution
  // too ill-conditioned, or within 1e-8 plus its error of the square's
  // boundary), or kDegenerate (the equation in w vanishes: eliminate the
  // other variable). `scale` bounds |E|, |F|, |G|.
  static int solve(const double e[2], const double f[2], const double g[2], const double h[2],
                   double scale, double s[2], double w[2]) {
    constexpr double kEdge = 1e-8;
    // h - F w = s (E + G w), so cross(h - F w, E + G w) = 0:
    // k2 w^2 + k1 w + k0 = 0.
    const double k2 = cross2(g, f);
    const double k1 = cross2(e, f) + cross2(h, g);
    const double k0 = cross2(h, e);
    // Size of the terms of k0, k1, k2, and a bound on their rounding.
    const double ref = scale * (scale + std::max(std::abs(h[0]), std::abs(h[1])));
    const double rounding = 1e-15 * ref;
    if (!(std::max({std::abs(k0), std::abs(k1), std::abs(k2)}) > 1e3 * rounding)) {
      return kDegenerate;
    }
    // No root on [lo, hi] = [-kEdge, 1 + kEdge] if the quadratic's Bernstein
    // coefficients there, P(lo), P(lo) + P'(lo) (hi - lo) / 2, P(hi), have one
    // sign (beyond their rounding).
    {
      constexpr double lo = -kEdge, hi = 1 + kEdge;
      const double b0 = (k2 * lo + k1) * lo + k0, b2 = (k2 * hi + k1) * hi + k0;
      const double b1 = b0 + (2 * k2 * lo + k1) * (0.5 * (hi - lo));
      const double margin = 10 * rounding;
      if (std::min({b0, b1, b2}) > margin || std::max({b0, b1, b2}) < -margin) return 0;
    }
    // A root r moves by <= 3 rounding / |P'(r)| = 3 rounding / sqrt(disc)
    // with the coefficients: keep that below 3e-10, far below kEdge.
    const double disc = k1 * k1 - 4 * k0 * k2;
    if (!(std::abs(disc) > 1e20 * rounding * rounding)) return kDoubt;
    if (disc < 0) return 0;
    const double q = -0.5 * (k1 + std::copysign(std::sqrt(disc), k1));  // != 0: disc > 0
    const double roots[2] = {k2 != 0 ? q / k2 : HUGE_VAL, k0 / q};
    // A bound on the errors of E + G w and h - F w, from that of w and rounding.
    const double tol = 1e-9 * scale;
    int n = 0;
    for (const double r : roots) {
      if (!(r > -kEdge && r < 1 + kEdge)) continue;  // also infinite
      if (r < kEdge || r > 1 - kEdge) return kDoubt;
      // s (E + G w) = h - F w.
      const double den[2] = {e[0] + g[0] * r, e[1] + g[1] * r};
      const double num[2] = {h[0] - f[0] * r, h[1] - f[1] * r};
      const double den_max = std::max(std::abs(den[0]), std::abs(den[1]));
      const double num_max = std::max(std::abs(num[0]), std::abs(num[1]));
      if (num_max > 1.1 * (den_max + tol) + tol) continue;  // |s| > 1.1
      // |error of s| <= tol (1 + |s|) / |den|: at most 1e-6.
      if (!(den_max > 2.1e6 * tol)) return kDoubt;
      const int c = std::abs(den[0]) >= std::abs(den[1]) ? 0 : 1;  // |den[c]| = den_max
      const double inv = 1 / den[c];
      const double x = num[c] * inv;
      const double x_err = tol * (1 + std::abs(x)) * std::abs(inv);
      if (!(x > -kEdge - x_err && x < 1 + kEdge + x_err)) continue;
      if (x < kEdge + x_err || x > 1 - kEdge - x_err) return kDoubt;
      s[n] = x;
      w[n] = r;
      ++n;
    }
    return n;
  }
  static double cross2(const double p[2], const double q[2]) { return p[0] * q[1] - p[1] * q[0]; }

  Patch patch_[6];
  double margin_ = 0;
};

}  // namespace detail

// Calls visit(i0, i1, j, k) for each maximal run of voxel centres
// (i0..i1, j, k) of `box` inside the element of corners x and map `map`
// (HexTrilinearMap(x)), see the top of the file; k, j, i ascending.
template <class VisitRun>
void for_each_voxel_run_inside_hex(const std::array<Vec3, 8>& x, const HexTrilinearMap& map,
                                   const IndexBox& box, VisitRun&& visit_run,
                                   VoxelScanStats* stats = nullptr) {
  if (box.empty()) return;
  // Few centres (a small element): Newton on each costs less than the
  // certificate and the patches.
  const std::int64_t num_centres = std::int64_t{box.hi[0] - box.lo[0] + 1} *
                                   (box.hi[1] - box.lo[1] + 1) * (box.hi[2] - box.lo[2] + 1);
  const bool certified = num_centres > 27 && detail::jacobian_certified_nonzero(map);
  std::optional<detail::HexRowCrossings> rows;
  if (certified) rows.emplace(x);
  std::optional<detail::HexNewtonClassifier> newton;  // made when first needed
  auto newton_inside = [&](double i, double j, double k) {
    if (!newton) newton.emplace(map);
    const double p[3] = {i, j, k};
    return newton->inside(p, stats);
  };
  if (stats != nullptr) {
    ++stats->elements;
    stats->certified += certified ? 1 : 0;
  }
  for (Index k = box.lo[2]; k <= box.hi[2]; ++k) {
    for (Index j = box.lo[1]; j <= box.hi[1]; ++j) {
      if (stats != nullptr) {
        ++stats->rows;
        stats->voxels += box.hi[0] - box.lo[0] + 1;
      }
      // The current run: run_lo..i - 1 (empty if run_lo == i).
      Index run_lo = 0;
      auto add = [&](Index i, bool inside) {
        if (!inside) {
          if (run_lo < i) visit_run(run_lo, i - 1, j, k);
          run_lo = i + 1;
        }
      };
      double t[2];
      int n = 0;
      if (certified && rows->crossings(j, k, t, n)) {
        if (stats != nullptr) ++stats->crossing_rows;
        if (n == 0) continue;
        // Inside on (t0, t1), outside elsewhere; Newton within m of either.
        const double m = rows->margin();
        const double from = std::max(t[0] - m, box.lo[0] - 1.0);
        const double to = std::min(t[1] + m, box.hi[0] + 1.0);
        if (!(from <= to)) continue;
        // ceil(from), floor(to), for |values| < 2^31.
        Index lo = static_cast<Index>(from), hi = static_cast<Index>(to);
        lo += lo < from ? 1 : 0;
        hi -= hi > to ? 1 : 0;
        lo = std::max(lo, box.lo[0]);
        hi = std::min(hi, box.hi[0]);
        run_lo = lo;
        for (Index i = lo; i <= hi; ++i) {
          const double s = i;
          if (!(s - t[0] > m && t[1] - s > m)) add(i, newton_inside(s, j, k));
        }
        add(hi + 1, false);
        continue;
      }
      run_lo = box.lo[0];
      for (Index i = box.lo[0]; i <= box.hi[0]; ++i) add(i, newton_inside(i, j, k));
      add(box.hi[0] + 1, false);
    }
  }
}

// Calls visit(i, j, k) for every voxel centre (i, j, k) of `box` inside the
// element, k, j, i ascending (the runs above one by one).
template <class Visit>
void for_each_voxel_inside_hex(const std::array<Vec3, 8>& x, const HexTrilinearMap& map,
                               const IndexBox& box, Visit&& visit,
                               VoxelScanStats* stats = nullptr) {
  for_each_voxel_run_inside_hex(
      x, map, box,
      [&](Index i0, Index i1, Index j, Index k) {
        for (Index i = i0; i <= i1; ++i) visit(i, j, k);
      },
      stats);
}

}  // namespace femesh

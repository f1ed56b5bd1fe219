#include "femesh/mesh/hex_barrier_energy.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "femesh/core/hex_convention.hpp"

// The hot loops over the 27 points are plain loops over arrays: with AVX2
// they run 4 doubles at a time instead of SSE2's 2. The build targets plain
// x86-64, so the entry points are compiled twice and the loader picks the
// AVX2 one where the processor has it (GCC's function multi-versioning),
// with the energy and validity code inlined into each.
// The results are the same bit for bit: no fused multiply-add (ISO C++ mode
// does not contract), no reassociation.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__ELF__)
#define FEMESH_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#define FEMESH_INLINE_IN_CLONES inline __attribute__((always_inline))
#else
#define FEMESH_AVX2_CLONES
#define FEMESH_INLINE_IN_CLONES inline
#endif

namespace femesh {
namespace {

// Edge e[a][p][q] runs along axis a from corner lo to corner hi, at position p
// of axis (a + 1) % 3 and q of axis (a + 2) % 3 (jacobian_bernstein's HexEdges).
struct EdgeTable {
  int lo[3][2][2];
  int hi[3][2][2];
};

constexpr EdgeTable make_edge_table() {
  EdgeTable t{};
  for (int a = 0; a < 3; ++a)
    for (int p = 0; p < 2; ++p)
      for (int q = 0; q < 2; ++q) {
        int lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
        lo[a] = 0;
        hi[a] = 1;
        lo[(a + 1) % 3] = hi[(a + 1) % 3] = p;
        lo[(a + 2) % 3] = hi[(a + 2) % 3] = q;
        t.lo[a][p][q] = hex::corner_at(lo[0], lo[1], lo[2]);
        t.hi[a][p][q] = hex::corner_at(hi[0], hi[1], hi[2]);
      }
  return t;
}
constexpr EdgeTable kEdge = make_edge_table();

// The 9 points of the shape terms (and of Verdict's scaled Jacobian): the 8
// corners and the centre of {0, 1/2, 1}^3, by index i + 3 j + 9 k.
constexpr int kShapePoints[9] = {0, 2, 6, 8, 18, 20, 24, 26, 13};

// Verdict's VERDICT_DBL_MIN: a shorter column makes the scaled Jacobian undefined.
constexpr double kDegenerateLength2 = 1.0e-30;

// chi(d, eps) = (d + sqrt(eps^2 + d^2)) / 2 and its derivative, in a form
// without cancellation for d << 0 (where chi = eps^2 / (2 (r - d))).
struct Chi {
  double value, derivative;
};
inline Chi chi(double d, double eps) {
  if (eps == 0.0) return {d, 1.0};  // callers have checked d > 0
  const double r = std::sqrt(eps * eps + d * d);
  if (d >= 0) return {0.5 * (d + r), 0.5 * (1.0 + d / r)};
  const double e2 = eps * eps;
  return {0.5 * e2 / (r - d), 0.5 * e2 / (r * (r - d))};
}

// c^(1/3) for c > 0 (finite), to full double precision: a bit-level first
// guess within a few percent, then Halley's iteration (cubic convergence),
// about 10 times cheaper than std::cbrt, which dominated the shape terms.
inline double cube_root(double c) {
  std::uint64_t bits;
  std::memcpy(&bits, &c, sizeof bits);
  bits = bits / 3 + 0x2A9F7893782DA1CEull;
  double t;
  std::memcpy(&t, &bits, sizeof t);
  for (int k = 0; k < 3; ++k) {
    const double t3 = t * t * t;
    t *= (t3 + 2.0 * c) / (2.0 * t3 + c);
  }
  return t;
}

// det J at the 27 points {0, 1/2, 1}^3, the columns of J there, and the
// cofactor column v x w of each point (the gradient of det J in u). Per
// point and per coordinate (structure of arrays), so that the loops over
// the 27 points are plain loops over arrays, which the compiler vectorises.
struct Jacobians {
  Vec3 col[3][9];  // column a at (t1, t2) of the other two axes: [a][t1 + 3 t2]
  // At point i + 3 j + 9 k: the columns u, v, w and v x w, coordinate by coordinate.
  double u[3][27], v[3][27], w[3][27], vw[3][27];
  double det[27];
  double length2(const double (&c)[3][27], int at) const {
    return c[0][at] * c[0][at] + c[1][at] * c[1][at] + c[2][at] * c[2][at];
  }

  // x(c): corner c's position (read straight from the mesh's nodes, no copy).
  template <class Corner>
  Jacobians(const Corner& x, const HexInverseSizes& inverse_sizes) {
    for (int a = 0; a < 3; ++a) {
      const double inverse_size = inverse_sizes[a];
      // Bilinear in (t1, t2) / 2 between the 4 edges along axis a: the
      // midpoints are means, exact halvings of sums.
      Vec3* c = col[a];
      c[0] = (x(kEdge.hi[a][0][0]) - x(kEdge.lo[a][0][0])) * inverse_size;
      c[2] = (x(kEdge.hi[a][1][0]) - x(kEdge.lo[a][1][0])) * inverse_size;
      c[6] = (x(kEdge.hi[a][0][1]) - x(kEdge.lo[a][0][1])) * inverse_size;
      c[8] = (x(kEdge.hi[a][1][1]) - x(kEdge.lo[a][1][1])) * inverse_size;
      c[1] = 0.5 * (c[0] + c[2]);
      c[7] = 0.5 * (c[6] + c[8]);
      c[3] = 0.5 * (c[0] + c[6]);
      c[5] = 0.5 * (c[2] + c[8]);
      c[4] = 0.5 * (c[1] + c[7]);
    }
    for (int k = 0; k < 3; ++k)
      for (int j = 0; j < 3; ++j)
        for (int i = 0; i < 3; ++i) {
          const int at = i + 3 * j + 9 * k;
          for (int d = 0; d < 3; ++d) {
            u[d][at] = col[0][j + 3 * k][d];
            v[d][at] = col[1][k + 3 * i][d];
            w[d][at] = col[2][i + 3 * j][d];
          }
        }
    for (int at = 0; at < 27; ++at) {
      vw[0][at] = v[1][at] * w[2][at] - v[2][at] * w[1][at];
      vw[1][at] = v[2][at] * w[0][at] - v[0][at] * w[2][at];
      vw[2][at] = v[0][at] * w[1][at] - v[1][at] * w[0][at];
    }
    for (int at = 0; at < 27; ++at)
      det[at] = u[0][at] * vw[0][at] + u[1][at] * vw[1][at] + u[2][at] * vw[2][at];
  }
};

// The Lagrange-to-Bernstein map of degree 2 along one axis (stride S, the
// other two strides O1, O2), and its transpose; compile-time strides so that
// the 9 lines unroll (the generic loop cost as much as the cross products).
template <int S, int O1, int O2>
inline void to_bernstein_axis(double f[27]) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double* line = f + a * O1 + b * O2;
      line[S] = 2.0 * line[S] - 0.5 * (line[0] + line[2 * S]);
    }
}
template <int S, int O1, int O2>
inline void bernstein_transpose_axis(double g[27]) {
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double* line = g + a * O1 + b * O2;
      const double mid = line[S];
      line[0] -= 0.5 * mid;
      line[2 * S] -= 0.5 * mid;
      line[S] = 2.0 * mid;
    }
}

// detail::lagrange_to_bernstein, unrolled (the same operations in the same order).
inline void to_bernstein(double f[27]) {
  to_bernstein_axis<1, 3, 9>(f);
  to_bernstein_axis<3, 9, 1>(f);
  to_bernstein_axis<9, 1, 3>(f);
}

// Its transpose: gradients with respect to the Bernstein coefficients to
// gradients with respect to the 27 values.
inline void bernstein_transpose(double g[27]) {
  bernstein_transpose_axis<1, 3, 9>(g);
  bernstein_transpose_axis<3, 9, 1>(g);
  bernstein_transpose_axis<9, 1, 3>(g);
}

// The Bernstein coefficients (into b) and the smallest of them.
double min_coefficient_of(const Jacobians& J, std::array<double, 27>& b) {
  for (int q = 0; q < 27; ++q) b[q] = J.det[q];
  to_bernstein(b.data());
  double m = b[0];
  for (double c : b) m = c < m ? c : m;
  return m;
}

// Verdict's scaled Jacobian from the evaluated Jacobians.
double scaled_jacobian_of(const Jacobians& J) {
  double sj = std::numeric_limits<double>::infinity();
  for (int at : kShapePoints) {
    const double lu = J.length2(J.u, at), lv = J.length2(J.v, at), lw = J.length2(J.w, at);
    if (lu <= kDegenerateLength2 || lv <= kDegenerateLength2 || lw <= kDegenerateLength2) {
      sj = -1.0;  // Verdict's 1e30, which femesh's summaries count as -1
      break;
    }
    const double s = J.det[at] / std::sqrt(lu * lv * lw);
    sj = s < sj ? s : sj;
  }
  return sj;
}

}  // namespace

double hex_mean_edge(const HexCorners& x) {
  double sum = 0;
  for (const auto& e : hex::kEdges) sum += (x[e[1]] - x[e[0]]).norm();
  return sum / 12.0;
}

std::array<double, 3> hex_axis_mean_edges(const HexCorners& x) {
  std::array<double, 3> mean{};
  for (int a = 0; a < 3; ++a) {
    double sum = 0;
    for (int p = 0; p < 2; ++p)
      for (int q = 0; q < 2; ++q) sum += (x[kEdge.hi[a][p][q]] - x[kEdge.lo[a][p][q]]).norm();
    mean[a] = sum / 4.0;
  }
  return mean;
}

HexInverseSizes hex_target_inverse_sizes(const HexCorners& x, double max_anisotropy) {
  const double m = hex_mean_edge(x);
  if (!(m > 0)) return {0.0, 0.0, 0.0};
  const HexInverseSizes cube{1.0 / m, 1.0 / m, 1.0 / m};
  if (!(max_anisotropy >= kElongatedFrom)) return cube;
  const std::array<double, 3> h = hex_axis_mean_edges(x);
  if (!hex_is_elongated(h)) return cube;
  const double middle = middle_axis(h);
  HexInverseSizes inverse;
  for (int a = 0; a < 3; ++a) inverse[a] = 1.0 / std::clamp(h[a], middle, max_anisotropy * middle);
  return inverse;
}

namespace {

template <class Corner>
FEMESH_INLINE_IN_CLONES HexBarrierValue validity_impl(const Corner& x,
                                                      const HexInverseSizes& inverse_sizes) {
  const Jacobians J(x, inverse_sizes);
  std::array<double, 27> b;
  HexBarrierValue r;
  r.min_coefficient = min_coefficient_of(J, b);
  r.min_scaled_jacobian = scaled_jacobian_of(J);
  return r;
}

template <class Corner>
FEMESH_INLINE_IN_CLONES HexBarrierValue energy_impl(const Corner& x,
                                                    const HexInverseSizes& inverse_sizes,
                                                    const HexBarrierParams& params,
                                                    HexGradient* gradient) {
  const Jacobians J(x, inverse_sizes);
  std::array<double, 27> b;
  HexBarrierValue r;
  r.min_coefficient = min_coefficient_of(J, b);
  const double eps = params.eps;
  if ((params.wall || eps == 0.0) && !(r.min_coefficient > 0)) {
    r.energy = std::numeric_limits<double>::infinity();
    if (gradient != nullptr) gradient->fill(Vec3::Zero());
    return r;
  }
  const double vw = params.volume_weight / 27.0;
  constexpr double sw = 1.0 / 9.0;

  // dE/d(det at point) and the shape terms' direct factor on the columns.
  double g_det[27];
  double volume = 0;
  for (int q = 0; q < 27; ++q) {
    const Chi c = chi(b[q], eps);
    const double num = b[q] * b[q] + 1.0;
    volume += num / (2.0 * c.value);
    g_det[q] = vw * (b[q] / c.value - num / (2.0 * c.value * c.value) * c.derivative);
  }
  bernstein_transpose(g_det);
  double shape = 0;
  double alpha[27] = {};
  for (int at : kShapePoints) {
    const double t = J.length2(J.u, at) + J.length2(J.v, at) + J.length2(J.w, at);
    const Chi c = chi(J.det[at], eps);
    const double c13 = cube_root(c.value);
    const double c23 = c13 * c13;
    const double s = t / (3.0 * c23);
    shape += s;
    g_det[at] += sw * (-2.0 / 3.0) * s / c.value * c.derivative;
    alpha[at] = sw * 2.0 / (3.0 * c23);
  }
  r.energy = sw * shape + vw * volume;
  if (gradient == nullptr) return r;

  // Back to the 27 columns (each shared by the 3 points along its own axis),
  // then to the 12 edges and the 8 corners. dE/du at a point is
  // g_det v x w + alpha u, and so on for v (w x u) and w (u x v); each term
  // first per point (a plain loop over arrays), then summed per column in
  // point order.
  double gu[2][3][27], gv[2][3][27], gw[2][3][27];  // [g_det term, alpha term]
  for (int at = 0; at < 27; ++at) {
    const double gd = g_det[at], al = alpha[at];
    const double ux = J.u[0][at], uy = J.u[1][at], uz = J.u[2][at];
    const double vx = J.v[0][at], vy = J.v[1][at], vz = J.v[2][at];
    const double wx = J.w[0][at], wy = J.w[1][at], wz = J.w[2][at];
    gu[0][0][at] = gd * J.vw[0][at];
    gu[0][1][at] = gd * J.vw[1][at];
    gu[0][2][at] = gd * J.vw[2][at];
    gv[0][0][at] = gd * (wy * uz - wz * uy);
    gv[0][1][at] = gd * (wz * ux - wx * uz);
    gv[0][2][at] = gd * (wx * uy - wy * ux);
    gw[0][0][at] = gd * (uy * vz - uz * vy);
    gw[0][1][at] = gd * (uz * vx - ux * vz);
    gw[0][2][at] = gd * (ux * vy - uy * vx);
    gu[1][0][at] = al * ux;
    gu[1][1][at] = al * uy;
    gu[1][2][at] = al * uz;
    gv[1][0][at] = al * vx;
    gv[1][1][at] = al * vy;
    gv[1][2][at] = al * vz;
    gw[1][0][at] = al * wx;
    gw[1][1][at] = al * wy;
    gw[1][2][at] = al * wz;
  }
  // The 3 points of a column: u's (j, k) = (t1, t2) along i, v's (k, i)
  // along j, w's (i, j) along k.
  auto column_sum = [](const double(&t)[2][3][27], int d, int first, int stride) {
    double sum = 0;
    for (int p = 0; p < 3; ++p) {
      sum += t[0][d][first + p * stride];
      sum += t[1][d][first + p * stride];
    }
    return sum;
  };
  Vec3 g_col[3][9];
  for (int t2 = 0; t2 < 3; ++t2)
    for (int t1 = 0; t1 < 3; ++t1)
      for (int d = 0; d < 3; ++d) {
        g_col[0][t1 + 3 * t2][d] = column_sum(gu, d, 3 * t1 + 9 * t2, 1);
        g_col[1][t1 + 3 * t2][d] = column_sum(gv, d, t2 + 9 * t1, 3);
        g_col[2][t1 + 3 * t2][d] = column_sum(gw, d, t1 + 3 * t2, 9);
      }
  HexGradient& g = *gradient;
  g.fill(Vec3::Zero());
  for (int a = 0; a < 3; ++a) {
    // The column blends of Jacobians, in reverse: midpoints hand their
    // gradient back to the two columns they are the mean of.
    Vec3* G = g_col[a];
    G[1] += 0.5 * G[4];
    G[7] += 0.5 * G[4];
    G[2] += 0.5 * G[5];
    G[8] += 0.5 * G[5];
    G[0] += 0.5 * G[3];
    G[6] += 0.5 * G[3];
    G[6] += 0.5 * G[7];
    G[8] += 0.5 * G[7];
    G[0] += 0.5 * G[1];
    G[2] += 0.5 * G[1];
    const Vec3* edge[2][2] = {{&G[0], &G[6]}, {&G[2], &G[8]}};  // [p][q]
    for (int p = 0; p < 2; ++p)
      for (int q = 0; q < 2; ++q) {
        const Vec3 ge = *edge[p][q] * inverse_sizes[a];
        g[kEdge.hi[a][p][q]] += ge;
        g[kEdge.lo[a][p][q]] -= ge;
      }
  }
  return r;
}

}  // namespace

HexBarrierValue hex_validity(const HexCorners& x, const HexInverseSizes& inverse_sizes) {
  return validity_impl([&](int c) -> const Vec3& { return x[c]; }, inverse_sizes);
}

FEMESH_AVX2_CLONES HexBarrierValue hex_validity(const std::vector<Vec3>& nodes, const Hex& hex,
                                                const HexInverseSizes& inverse_sizes) {
  return validity_impl([&](int c) -> const Vec3& { return nodes[hex[c]]; }, inverse_sizes);
}

HexBarrierValue hex_barrier_energy(const HexCorners& x, const HexInverseSizes& inverse_sizes,
                                   const HexBarrierParams& params, HexGradient* gradient) {
  return energy_impl([&](int c) -> const Vec3& { return x[c]; }, inverse_sizes, params, gradient);
}

FEMESH_AVX2_CLONES HexBarrierValue hex_barrier_energy(const std::vector<Vec3>& nodes,
                                                      const Hex& hex,
                                                      const HexInverseSizes& inverse_sizes,
                                                      const HexBarrierParams& params,
                                                      HexGradient* gradient) {
  return energy_impl([&](int c) -> const Vec3& { return nodes[hex[c]]; }, inverse_sizes, params,
                     gradient);
}

}  // namespace femesh

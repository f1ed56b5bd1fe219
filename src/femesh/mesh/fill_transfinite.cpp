#include "femesh/mesh/fill_transfinite.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <cmath>

namespace femesh {

std::vector<double> graded_parameters(Index n, double ratio) {
  std::vector<double> t(static_cast<size_t>(n) + 1);
  // Element k has length q^k; first / last = q^-(n-1) = ratio.
  const double q = n > 1 ? std::pow(ratio, -1.0 / double(n - 1)) : 1.0;
  double sum = 0;
  t[0] = 0;
  for (Index k = 0; k < n; ++k) {
    sum += std::pow(q, double(k));
    t[k + 1] = sum;
  }
  for (double& v : t) v /= sum;
  t[n] = 1.0;
  return t;
}

void fill_transfinite(const BlockGrid& g, std::vector<Vec3>& x) {
  std::array<std::vector<double>, 3> params;
  for (int a = 0; a < 3; ++a) params[a] = graded_parameters(g.div[a], 1.0);
  fill_transfinite(g, params, x);
}

void fill_transfinite(const BlockGrid& g, const std::array<std::vector<double>, 3>& params,
                      std::vector<Vec3>& x) {
  const Index I = g.div[0], J = g.div[1], K = g.div[2];
  auto at = [&](Index i, Index j, Index k) -> const Vec3& { return x[g.node(i, j, k)]; };

  tbb::parallel_for(tbb::blocked_range<Index>(1, K), [&](const tbb::blocked_range<Index>& r) {
    for (Index k = r.begin(); k != r.end(); ++k) {
      const double w = params[2][k], w1 = 1 - w;
      for (Index j = 1; j < J; ++j) {
        const double v = params[1][j], v1 = 1 - v;
        for (Index i = 1; i < I; ++i) {
          const double u = params[0][i], u1 = 1 - u;
          // Faces.
          const Vec3 faces = u1 * at(0, j, k) + u * at(I, j, k) + v1 * at(i, 0, k) +
                             v * at(i, J, k) + w1 * at(i, j, 0) + w * at(i, j, K);
          // Edges: along i (fixed j, k ends), along j, along k.
          const Vec3 edges = v1 * w1 * at(i, 0, 0) + v * w1 * at(i, J, 0) + v1 * w * at(i, 0, K) +
                             v * w * at(i, J, K) + u1 * w1 * at(0, j, 0) + u * w1 * at(I, j, 0) +
                             u1 * w * at(0, j, K) + u * w * at(I, j, K) + u1 * v1 * at(0, 0, k) +
                             u * v1 * at(I, 0, k) + u1 * v * at(0, J, k) + u * v * at(I, J, k);
          // Corners.
          const Vec3 corners = w1 * (v1 * (u1 * at(0, 0, 0) + u * at(I, 0, 0)) +
                                     v * (u1 * at(0, J, 0) + u * at(I, J, 0))) +
                               w * (v1 * (u1 * at(0, 0, K) + u * at(I, 0, K)) +
                                    v * (u1 * at(0, J, K) + u * at(I, J, K)));
          x[g.node(i, j, k)] = faces - edges + corners;
        }
      }
    }
  });
}

}  // namespace femesh

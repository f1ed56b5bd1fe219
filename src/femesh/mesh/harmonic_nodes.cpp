#include "femesh/mesh/harmonic_nodes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <cmath>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

using Range = tbb::blocked_range<size_t>;
constexpr size_t kGrain = 2048;

// Component-wise dot products of two fields, deterministic in any thread count.
Vec3 dot3(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  return tbb::parallel_deterministic_reduce(
      Range(0, a.size(), kGrain), Vec3(Vec3::Zero()),
      [&](const Range& r, Vec3 sum) {
        for (size_t s = r.begin(); s != r.end(); ++s) sum += a[s].cwiseProduct(b[s]);
        return sum;
      },
      [](const Vec3& x, const Vec3& y) -> Vec3 { return x + y; });
}

// Sum over a range of nodes, deterministic in any thread count.
template <class T, class F>
T deterministic_sum(size_t n, T zero, F&& term) {
  return tbb::parallel_deterministic_reduce(
      Range(0, n, kGrain), zero,
      [&](const Range& r, T sum) {
        for (size_t s = r.begin(); s != r.end(); ++s) sum += term(s);
        return sum;
      },
      [](const T& x, const T& y) -> T { return x + y; });
}

}  // namespace

HarmonicReport harmonic_nodes(const NodeAdjacency& adjacency, const std::vector<Index>& which,
                              const HarmonicOptions& options, std::vector<Vec3>& nodes) {
  if (options.max_iterations < 0) throw InputError("--interior-smooth", "must be >= 0 iterations");
  HarmonicReport report;
  if (options.max_iterations == 0 || which.empty()) return report;
  const size_t n = which.size();
  const auto& off = adjacency.offsets;
  const auto& nb = adjacency.neighbours;
  for (Index node : which) {
    if (adjacency.degree(node) == 0) {
      throw InputError("harmonic nodes", "a free node has no neighbours");
    }
  }
  // The search direction lives on the global numbering with zeros on fixed
  // nodes, so A p is just the graph Laplacian of p over all neighbours.
  std::vector<Vec3> p(nodes.size(), Vec3::Zero());
  std::vector<Vec3> r(n), z(n), q(n);
  // r = b - A x: each node's neighbour sum minus degree times itself.
  tbb::parallel_for(Range(0, n, kGrain), [&](const Range& rg) {
    for (size_t s = rg.begin(); s != rg.end(); ++s) {
      const Index v = which[s];
      Vec3 sum = Vec3::Zero();
      for (Index a = off[v]; a < off[v + 1]; ++a) sum += nodes[nb[a]];
      const double deg = off[v + 1] - off[v];
      r[s] = sum - deg * nodes[v];
      z[s] = r[s] / deg;
      p[v] = z[s];
    }
  });
  const double edge_sum = deterministic_sum(n, 0.0, [&](size_t s) {
    double e = 0;
    const Index v = which[s];
    for (Index a = off[v]; a < off[v + 1]; ++a) e += (nodes[nb[a]] - nodes[v]).norm();
    return e;
  });
  const double edges = static_cast<double>(
      deterministic_sum(n, Index{0}, [&](size_t s) { return adjacency.degree(which[s]); }));
  const double mean_edge = edge_sum > 0 ? edge_sum / edges : 1.0;
  // The stopping measure: RMS of each node's distance from its neighbours'
  // mean (r / deg is that displacement), relative to the mean edge length.
  auto residual = [&] { return std::sqrt(dot3(z, z).sum() / double(n)) / mean_edge; };
  Vec3 rz = dot3(r, z);
  report.relative_residual = residual();
  while (report.iterations < options.max_iterations &&
         report.relative_residual > options.tolerance) {
    tbb::parallel_for(Range(0, n, kGrain), [&](const Range& rg) {
      for (size_t s = rg.begin(); s != rg.end(); ++s) {
        const Index v = which[s];
        Vec3 sum = double(off[v + 1] - off[v]) * p[v];
        for (Index a = off[v]; a < off[v + 1]; ++a) sum -= p[nb[a]];
        q[s] = sum;
      }
    });
    const Vec3 pq = deterministic_sum(
        n, Vec3(Vec3::Zero()), [&](size_t s) -> Vec3 { return p[which[s]].cwiseProduct(q[s]); });
    Vec3 alpha;
    for (int c = 0; c < 3; ++c) alpha[c] = pq[c] > 0 ? rz[c] / pq[c] : 0.0;
    tbb::parallel_for(Range(0, n, kGrain), [&](const Range& rg) {
      for (size_t s = rg.begin(); s != rg.end(); ++s) {
        const Index v = which[s];
        nodes[v] += alpha.cwiseProduct(p[v]);
        r[s] -= alpha.cwiseProduct(q[s]);
        z[s] = r[s] / double(off[v + 1] - off[v]);
      }
    });
    const Vec3 rz_next = dot3(r, z);
    Vec3 beta;
    for (int c = 0; c < 3; ++c) beta[c] = rz[c] > 0 ? rz_next[c] / rz[c] : 0.0;
    rz = rz_next;
    tbb::parallel_for(Range(0, n, kGrain), [&](const Range& rg) {
      for (size_t s = rg.begin(); s != rg.end(); ++s) {
        const Index v = which[s];
        p[v] = z[s] + beta.cwiseProduct(p[v]);
      }
    });
    ++report.iterations;
    report.relative_residual = residual();
  }
  return report;
}

}  // namespace femesh

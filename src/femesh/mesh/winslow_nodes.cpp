#include "femesh/mesh/winslow_nodes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

#include "femesh/core/error.hpp"
#include "femesh/core/hex_convention.hpp"
#include "femesh/mesh/node_adjacency.hpp"
#include "femesh/mesh/node_hex_incidence.hpp"

namespace femesh {
namespace {

using Stencil = std::array<Index, 27>;  // node at logical (i, j, k) in {-1,0,1}^3
constexpr int at(int i, int j, int k) { return (i + 1) + 3 * (j + 1) + 9 * (k + 1); }

// The 3 x 3 x 3 logical neighbourhood of node n from its 8 hexes, or false
// if n is not a regular node.
bool logical_stencil(Index n, const std::vector<Hex>& hexes, const NodeHexIncidence& inc,
                     Stencil& out) {
  if (inc.degree(n) != 8) return false;
  // The 6 edge neighbours, and the hexes each appears in (as a bit mask).
  std::array<Index, 6> nb{};
  std::array<unsigned, 6> in{};
  int count = 0;
  for (Index s = inc.offsets[n], k = 0; s < inc.offsets[n + 1]; ++s, ++k) {
    const Hex& h = hexes[inc.slots[s] / 8];
    const int c = inc.slots[s] % 8;
    for (int f : hex::kCornerFrames[c]) {
      const Index m = h[f];
      int q = 0;
      while (q < count && nb[q] != m) ++q;
      if (q == count) {
        if (count == 6) return false;
        nb[count++] = m;
      }
      in[q] |= 1u << k;
    }
  }
  if (count != 6) return false;
  // Opposite neighbours never share a hex; each must have exactly one.
  std::array<int, 6> opposite{};
  for (int a = 0; a < 6; ++a) {
    int found = -1, num = 0;
    for (int b = 0; b < 6; ++b)
      if (b != a && (in[a] & in[b]) == 0) {
        found = b;
        ++num;
      }
    if (num != 1) return false;
    opposite[a] = found;
  }
  // Logical directions: pairs by first appearance, + for the smaller node id.
  std::array<std::array<int, 3>, 6> dir{};
  int axis = 0;
  std::array<bool, 6> done{};
  for (int a = 0; a < 6; ++a) {
    if (done[a]) continue;
    const int b = opposite[a];
    const int plus = nb[a] < nb[b] ? a : b, minus = plus == a ? b : a;
    dir[plus] = {0, 0, 0};
    dir[minus] = {0, 0, 0};
    dir[plus][axis] = 1;
    dir[minus][axis] = -1;
    done[a] = done[b] = true;
    ++axis;
  }
  out.fill(-1);
  out[at(0, 0, 0)] = n;
  for (Index s = inc.offsets[n]; s < inc.offsets[n + 1]; ++s) {
    const Hex& h = hexes[inc.slots[s] / 8];
    const int c = inc.slots[s] % 8;
    const auto& uc = hex::kCornerUvw[c];
    // The logical step of each of this hex's local axes at corner c.
    std::array<std::array<int, 3>, 3> step{};
    for (int la = 0; la < 3; ++la) {
      std::array<int, 3> u = uc;
      u[la] = 1 - u[la];
      const Index m = h[hex::corner_at(u[0], u[1], u[2])];
      int q = 0;
      while (nb[q] != m) ++q;
      step[la] = dir[q];
    }
    for (int c2 = 0; c2 < 8; ++c2) {
      std::array<int, 3> p{0, 0, 0};
      for (int la = 0; la < 3; ++la) {
        if (hex::kCornerUvw[c2][la] == uc[la]) continue;
        for (int g = 0; g < 3; ++g) p[g] += step[la][g];
      }
      Index& slot = out[at(p[0], p[1], p[2])];
      if (slot >= 0 && slot != h[c2]) return false;
      slot = h[c2];
    }
  }
  return std::find(out.begin(), out.end(), Index{-1}) == out.end();
}

// One Winslow update of the node at the stencil's centre.
Vec3 winslow_point(const Stencil& st, const std::vector<Vec3>& x) {
  auto X = [&](int i, int j, int k) -> const Vec3& { return x[st[at(i, j, k)]]; };
  Eigen::Matrix3d J;
  J.col(0) = 0.5 * (X(1, 0, 0) - X(-1, 0, 0));
  J.col(1) = 0.5 * (X(0, 1, 0) - X(0, -1, 0));
  J.col(2) = 0.5 * (X(0, 0, 1) - X(0, 0, -1));
  const Eigen::Matrix3d g = J.transpose() * J;
  // Cofactors of the symmetric g: det(g) times its inverse.
  Eigen::Matrix3d a;
  a(0, 0) = g(1, 1) * g(2, 2) - g(1, 2) * g(1, 2);
  a(1, 1) = g(0, 0) * g(2, 2) - g(0, 2) * g(0, 2);
  a(2, 2) = g(0, 0) * g(1, 1) - g(0, 1) * g(0, 1);
  a(0, 1) = g(0, 2) * g(1, 2) - g(0, 1) * g(2, 2);
  a(0, 2) = g(0, 1) * g(1, 2) - g(0, 2) * g(1, 1);
  a(1, 2) = g(0, 1) * g(0, 2) - g(0, 0) * g(1, 2);
  const double diag = a(0, 0) + a(1, 1) + a(2, 2);
  if (!(diag > 0)) return X(0, 0, 0);
  auto cross_term = [&](int p, int q) {
    int d1[3] = {0, 0, 0}, d2[3] = {0, 0, 0};
    d1[p] = 1;
    d2[q] = 1;
    return 0.25 * (X(d1[0] + d2[0], d1[1] + d2[1], d1[2] + d2[2]) -
                   X(d1[0] - d2[0], d1[1] - d2[1], d1[2] - d2[2]) -
                   X(-d1[0] + d2[0], -d1[1] + d2[1], -d1[2] + d2[2]) +
                   X(-d1[0] - d2[0], -d1[1] - d2[1], -d1[2] - d2[2]));
  };
  const Vec3 sum =
      a(0, 0) * (X(1, 0, 0) + X(-1, 0, 0)) + a(1, 1) * (X(0, 1, 0) + X(0, -1, 0)) +
      a(2, 2) * (X(0, 0, 1) + X(0, 0, -1)) +
      2 * (a(0, 1) * cross_term(0, 1) + a(0, 2) * cross_term(0, 2) + a(1, 2) * cross_term(1, 2));
  return sum / (2 * diag);
}

// Point Gauss-Seidel sweeps on one level (its hexes, its free nodes).
WinslowReport sweep_level(const std::vector<Hex>& hexes, const std::vector<Index>& which,
                          const WinslowOptions& options, std::vector<Vec3>& nodes) {
  WinslowReport report;
  if (which.empty() || options.max_iterations == 0) return report;
  const Index num_nodes = static_cast<Index>(nodes.size());
  const NodeHexIncidence inc = node_hex_incidence(num_nodes, hexes);
  const NodeAdjacency edges = hex_edge_adjacency(num_nodes, hexes);
  std::vector<Stencil> stencil(which.size());
  std::vector<std::uint8_t> regular(which.size(), 0);
  tbb::parallel_for(tbb::blocked_range<size_t>(0, which.size(), 1024),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t s = r.begin(); s != r.end(); ++s)
                        regular[s] = logical_stencil(which[s], hexes, inc, stencil[s]);
                    });
  report.regular_nodes = static_cast<Index>(std::count(regular.begin(), regular.end(), 1));
  report.irregular_nodes = static_cast<Index>(which.size()) - report.regular_nodes;
  double edge_sum = 0;
  Index edge_count = 0;
  for (Index n : which)
    for (Index a = edges.offsets[n]; a < edges.offsets[n + 1]; ++a) {
      edge_sum += (nodes[edges.neighbours[a]] - nodes[n]).norm();
      ++edge_count;
    }
  const double mean_edge = edge_count > 0 && edge_sum > 0 ? edge_sum / edge_count : 1.0;
  // Over-relaxation only where every node has the full stencil: next to
  // irregular nodes (an O-grid's core edges, Laplacian there) it lowered the
  // phalanx O-grid's final minimum scaled Jacobian from above 0.52 to 0.15.
  const double relax = report.irregular_nodes == 0 ? options.relax : std::min(options.relax, 1.0);
  const auto classes = colour_classes(hex_node_adjacency(num_nodes, hexes), which);
  std::vector<double> move2(which.size(), 0.0);
  for (int it = 0; it < options.max_iterations; ++it) {
    for (const std::vector<size_t>& cls : classes) {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, cls.size(), 256),
                        [&](const tbb::blocked_range<size_t>& r) {
                          for (size_t q = r.begin(); q != r.end(); ++q) {
                            const size_t s = cls[q];
                            const Index n = which[s];
                            Vec3 target;
                            if (regular[s]) {
                              target = winslow_point(stencil[s], nodes);
                            } else {
                              target = Vec3::Zero();
                              const Index b = edges.offsets[n], e = edges.offsets[n + 1];
                              for (Index a = b; a < e; ++a) target += nodes[edges.neighbours[a]];
                              target = e > b ? Vec3(target / double(e - b)) : nodes[n];
                            }
                            const Vec3 step = relax * (target - nodes[n]);
                            move2[s] = step.squaredNorm();
                            nodes[n] += step;
                          }
                        });
    }
    double sum = 0;
    for (double m : move2) sum += m;
    report.iterations = it + 1;
    report.relative_residual = std::sqrt(sum / double(which.size())) / mean_edge;
    if (report.relative_residual < options.tolerance) break;
  }
  return report;
}

// The free nodes of `which` that are corners of `hexes`.
std::vector<Index> free_nodes_of(const std::vector<Hex>& hexes, const std::vector<Index>& which,
                                 Index num_nodes) {
  std::vector<std::uint8_t> on(static_cast<size_t>(num_nodes), 0);
  for (const Hex& h : hexes)
    for (Index n : h) on[n] = 1;
  std::vector<Index> out;
  for (Index n : which)
    if (on[n]) out.push_back(n);
  return out;
}

// The nodes of the level below that are not on `level` take the mean move
// of their parents (from `start`); fixed nodes stay.
void prolongate(const WinslowLevel& level, const std::vector<std::uint8_t>& is_free,
                const std::vector<Vec3>& start, std::vector<Vec3>& nodes) {
  tbb::parallel_for(tbb::blocked_range<size_t>(0, level.fine.size(), 4096),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t q = r.begin(); q != r.end(); ++q) {
                        const Index n = level.fine[q];
                        if (!is_free[n]) continue;
                        const Index b = level.parent_offsets[q], e = level.parent_offsets[q + 1];
                        Vec3 move = Vec3::Zero();
                        for (Index a = b; a < e; ++a)
                          move += nodes[level.parents[a]] - start[level.parents[a]];
                        nodes[n] = start[n] + move / double(e - b);
                      }
                    });
}

}  // namespace

WinslowReport winslow_nodes(const std::vector<Hex>& hexes, const std::vector<Index>& which,
                            const WinslowOptions& options, std::vector<Vec3>& nodes,
                            const std::vector<WinslowLevel>& coarser) {
  if (options.max_iterations < 0) throw InputError("elliptic interior", "iterations must be >= 0");
  if (!(options.relax > 0 && options.relax < 2)) {
    throw InputError("elliptic interior", "relax must be in (0, 2)");
  }
  const Index num_nodes = static_cast<Index>(nodes.size());
  for (const WinslowLevel& level : coarser) {
    if (level.parent_offsets.size() != level.fine.size() + 1 ||
        level.parent_offsets.back() != static_cast<Index>(level.parents.size()))
      throw InputError("elliptic interior", "a coarser level's parents do not match its nodes");
    for (const Hex& h : level.hexes)
      for (Index n : h)
        if (n < 0 || n >= num_nodes)
          throw InputError("elliptic interior", "a coarser level names a node out of range");
    for (Index n : level.fine)
      if (n < 0 || n >= num_nodes)
        throw InputError("elliptic interior", "a coarser level names a node out of range");
    for (Index n : level.parents)
      if (n < 0 || n >= num_nodes)
        throw InputError("elliptic interior", "a coarser level names a node out of range");
  }
  if (which.empty() || options.max_iterations == 0 || coarser.empty())
    return sweep_level(hexes, which, options, nodes);
  // Coarsest first; each level's moves carried to the next finer one.
  std::vector<std::uint8_t> is_free(static_cast<size_t>(num_nodes), 0);
  for (Index n : which) is_free[n] = 1;
  const std::vector<Vec3> start = nodes;
  int coarse_sweeps = 0;
  for (size_t l = coarser.size(); l-- > 0;) {
    const WinslowLevel& level = coarser[l];
    coarse_sweeps +=
        sweep_level(level.hexes, free_nodes_of(level.hexes, which, num_nodes), options, nodes)
            .iterations;
    prolongate(level, is_free, start, nodes);
  }
  WinslowReport report = sweep_level(hexes, which, options, nodes);
  report.coarse_sweeps = coarse_sweeps;
  report.levels = static_cast<int>(coarser.size()) + 1;
  return report;
}

}  // namespace femesh

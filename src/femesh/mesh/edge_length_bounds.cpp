// See edge_length_bounds.hpp.
#include "femesh/mesh/edge_length_bounds.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdint>
#include <limits>

#include "femesh/core/error.hpp"

namespace femesh {

EdgeLengthBounds bounds_in_submesh(const EdgeLengthBounds& bounds,
                                   const std::vector<Index>& node_of, Index num_nodes) {
  std::vector<Index> local(static_cast<size_t>(num_nodes), -1);
  for (size_t l = 0; l < node_of.size(); ++l) local[node_of[l]] = static_cast<Index>(l);
  EdgeLengthBounds sub;
  for (size_t e = 0; e < bounds.edges.size(); ++e) {
    const auto [a, b] = bounds.edges[e];
    if (a < 0 || b < 0 || a >= num_nodes || b >= num_nodes) continue;
    if (local[a] < 0 || local[b] < 0) continue;
    sub.edges.push_back({local[a], local[b]});
    sub.min_length.push_back(bounds.min_length[e]);
  }
  return sub;
}

EdgeLengthGuard::EdgeLengthGuard(const EdgeLengthBounds& bounds, const std::vector<Vec3>& nodes) {
  const Index num_nodes = static_cast<Index>(nodes.size());
  if (bounds.min_length.size() != bounds.edges.size())
    throw InputError(
        "edge length bounds",
        fmt::format("{} minima for {} edges", bounds.min_length.size(), bounds.edges.size()));
  offsets_.assign(static_cast<size_t>(num_nodes) + 1, 0);
  for (size_t e = 0; e < bounds.edges.size(); ++e) {
    for (Index n : bounds.edges[e])
      if (n < 0 || n >= num_nodes)
        throw InputError(fmt::format("edge length bound {}", e),
                         fmt::format("names node {} of {}", n, num_nodes));
    ++offsets_[bounds.edges[e][0] + 1];
    ++offsets_[bounds.edges[e][1] + 1];
  }
  for (Index n = 0; n < num_nodes; ++n) offsets_[n + 1] += offsets_[n];
  other_.resize(static_cast<size_t>(offsets_.back()));
  minimum_.resize(other_.size());
  std::vector<Index> fill(offsets_.begin(), offsets_.end() - 1);
  for (size_t e = 0; e < bounds.edges.size(); ++e) {
    const auto [a, b] = bounds.edges[e];
    // Never shorter than the bound, nor than the edge is now where it is
    // shorter already (a hair less, so that rounding never refuses the start).
    const double now = (nodes[a] - nodes[b]).norm() * (1 - 1e-12);
    const double minimum = std::min(bounds.min_length[e], now);
    other_[fill[a]] = b, minimum_[fill[a]++] = minimum;
    other_[fill[b]] = a, minimum_[fill[b]++] = minimum;
  }
}

bool EdgeLengthGuard::admits(const std::vector<Vec3>& nodes, Index n) const {
  return admits_at(nodes, n, nodes[n]);
}

bool EdgeLengthGuard::admits_at(const std::vector<Vec3>& nodes, Index n, const Vec3& p) const {
  if (other_.empty()) return true;
  for (Index a = offsets_[n]; a < offsets_[n + 1]; ++a)
    if ((nodes[other_[a]] - p).squaredNorm() < minimum_[a] * minimum_[a]) return false;
  return true;
}

EdgeBoundedProblem::EdgeBoundedProblem(LbfgsProblem& inner, const EdgeLengthGuard& guard,
                                       const std::vector<Index>& variables,
                                       const std::vector<Vec3>& nodes)
    : inner_(inner), nodes_(nodes), broken_(variables.size(), 0) {
  if (guard.empty()) return;
  for (size_t v = 0; v < variables.size(); ++v) {
    const std::span<const Index> others = guard.others(variables[v]);
    const std::span<const double> minima = guard.minima(variables[v]);
    for (size_t k = 0; k < others.size(); ++k) {
      const auto it = std::lower_bound(variables.begin(), variables.end(), others[k]);
      const long w = it != variables.end() && *it == others[k] ? it - variables.begin() : -1;
      bounds_.push_back({v, others[k], w, minima[k]});
    }
  }
}

double EdgeBoundedProblem::evaluate(std::span<const double> x, std::span<double> gradient) {
  walled_ = false;
  if (!bounds_.empty()) {
    auto at = [&](size_t v) { return Vec3(x[3 * v], x[3 * v + 1], x[3 * v + 2]); };
    std::fill(broken_.begin(), broken_.end(), 0);
    for (const Bound& b : bounds_) {
      const Vec3 other =
          b.other_variable >= 0 ? at(static_cast<size_t>(b.other_variable)) : nodes_[b.other];
      if ((at(b.variable) - other).squaredNorm() < b.minimum * b.minimum) {
        broken_[b.variable] = 1;
        if (b.other_variable >= 0) broken_[static_cast<size_t>(b.other_variable)] = 1;
        walled_ = true;
      }
    }
    if (walled_) return std::numeric_limits<double>::infinity();
  }
  return inner_.evaluate(x, gradient);
}

bool EdgeBoundedProblem::shrink_blocked(std::span<double> d) {
  if (!walled_) return inner_.shrink_blocked(d);
  bool shrunk = false;
  for (size_t v = 0; v < broken_.size(); ++v) {
    if (!broken_[v]) continue;
    for (int c = 0; c < 3; ++c) {
      shrunk = shrunk || d[3 * v + c] != 0;
      d[3 * v + c] *= 0.25;
    }
  }
  return shrunk;
}

}  // namespace femesh

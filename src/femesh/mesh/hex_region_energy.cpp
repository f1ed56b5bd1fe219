#include "femesh/mesh/hex_region_energy.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <cmath>

#include "femesh/core/hex_convention.hpp"

namespace femesh {
namespace {

// Fixed chunk sizes: the partition of every reduction depends on the sizes
// alone, never on the number of threads.
constexpr size_t kHexChunk = 512;
constexpr size_t kNodeChunk = 1024;

template <class F>
void parallel_chunks(size_t n, size_t chunk, F&& f) {
  const size_t num_chunks = (n + chunk - 1) / chunk;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, num_chunks, 1),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t c = r.begin(); c != r.end(); ++c)
                        f(c, c * chunk, std::min(n, (c + 1) * chunk));
                    });
}

Vec3 load(std::span<const double> x, size_t v) { return {x[3 * v], x[3 * v + 1], x[3 * v + 2]}; }
void save(std::span<double> x, size_t v, const Vec3& p) {
  x[3 * v] = p.x();
  x[3 * v + 1] = p.y();
  x[3 * v + 2] = p.z();
}

}  // namespace

HexRegionEnergy::HexRegionEnergy(std::vector<Vec3>& nodes, const std::vector<Hex>& hexes,
                                 const NodeHexIncidence& incidence,
                                 const std::vector<HexInverseSizes>& inverse_sizes,
                                 std::vector<Index> variables, std::vector<std::uint8_t> sliding,
                                 const SurfaceConstraint* surface, double max_move,
                                 double wall_margin)
    : nodes_(nodes),
      mesh_hexes_(hexes),
      inverse_sizes_(inverse_sizes),
      surface_(surface),
      vars_(std::move(variables)),
      sliding_(std::move(sliding)),
      max_move_(max_move),
      wall_margin_(wall_margin) {
  if (surface_ == nullptr) sliding_.assign(vars_.size(), 0);
  // The energy hexes: every hex with a variable corner, ascending.
  std::vector<Index> hex_list;
  for (Index n : vars_)
    for (Index a = incidence.offsets[n]; a < incidence.offsets[n + 1]; ++a)
      hex_list.push_back(incidence.slots[a] / 8);
  std::sort(hex_list.begin(), hex_list.end());
  hex_list.erase(std::unique(hex_list.begin(), hex_list.end()), hex_list.end());
  hexes_ = std::move(hex_list);
  // Each variable's slots in the local gradient buffer, in increasing hex order.
  slot_offsets_.assign(vars_.size() + 1, 0);
  for (size_t v = 0; v < vars_.size(); ++v)
    slot_offsets_[v + 1] = slot_offsets_[v] + incidence.degree(vars_[v]);
  slots_.resize(slot_offsets_.back());
  size_.assign(vars_.size(), 0.0);
  for (size_t v = 0; v < vars_.size(); ++v) {
    const Index n = vars_[v];
    double edge_sum = 0;
    int num_edges = 0;
    Index out = slot_offsets_[v];
    for (Index a = incidence.offsets[n]; a < incidence.offsets[n + 1]; ++a) {
      const Index h = incidence.slots[a] / 8, c = incidence.slots[a] % 8;
      const auto local = std::lower_bound(hexes_.begin(), hexes_.end(), h) - hexes_.begin();
      slots_[out++] = static_cast<Index>(8 * local + c);
      for (const auto& e : hex::kEdges) {
        if (e[0] == c || e[1] == c) {
          edge_sum += (nodes_[hexes[h][e[1]]] - nodes_[hexes[h][e[0]]]).norm();
          ++num_edges;
        }
      }
    }
    size_[v] = num_edges > 0 ? edge_sum / num_edges : 0.0;
  }
  triangle_.assign(vars_.size(), -1);
  normal_.assign(vars_.size(), Vec3::Zero());
  hex_gradient_.resize(hexes_.size());
  soft_.assign(hexes_.size(), 0);
  trial_min_b_.assign(hexes_.size(), 0.0);
  hex_energy_.assign(hexes_.size(), 0.0);
  dirty_.assign(hexes_.size(), 0);
  moved_.assign(vars_.size(), 0);
  shrunk_.assign(vars_.size(), 0);
  current_min_b_.assign(hexes_.size(), 0.0);
  const size_t num_chunks = (hexes_.size() + kHexChunk - 1) / kHexChunk;
  chunk_energy_.resize(num_chunks);
  chunk_invalid_.resize(num_chunks);
}

void HexRegionEnergy::set_soft(const std::vector<std::uint8_t>& soft) {
  for (size_t l = 0; l < hexes_.size(); ++l) soft_[l] = soft[hexes_[l]];
  stale_ = true;
}

std::vector<double> HexRegionEnergy::start() {
  std::vector<double> x(3 * vars_.size());
  parallel_chunks(vars_.size(), kNodeChunk, [&](size_t, size_t lo, size_t hi) {
    for (size_t v = lo; v < hi; ++v) {
      const Vec3& p = nodes_[vars_[v]];
      if (sliding_[v]) {
        const ClosestPointIndex::Hit hit = surface_->index.closest(p);
        triangle_[v] = hit.triangle;
        normal_[v] = surface_->triangle_normal(hit.triangle);
      }
      save(x, v, p);
    }
  });
  return x;
}

void HexRegionEnergy::store(std::span<const double> x) {
  parallel_chunks(vars_.size(), kNodeChunk, [&](size_t, size_t lo, size_t hi) {
    for (size_t v = lo; v < hi; ++v) nodes_[vars_[v]] = load(x, v);
  });
  stale_ = true;  // the per-hex values no longer match the nodes
}

double HexRegionEnergy::evaluate(std::span<const double> x, std::span<double> gradient) {
  // Only hexes with a corner that moved since the last evaluation are
  // evaluated again (a line search that shrinks a few blocked nodes moves
  // only those); every chunk's sums are then redone from the per-hex values
  // in order, so the result is the same as evaluating everything.
  parallel_chunks(vars_.size(), kNodeChunk, [&](size_t, size_t lo, size_t hi) {
    for (size_t v = lo; v < hi; ++v) {
      const Vec3 p = load(x, v);
      moved_[v] = stale_ || p != nodes_[vars_[v]] ? 1 : 0;
      if (moved_[v]) nodes_[vars_[v]] = p;
    }
  });
  const size_t num_moved = static_cast<size_t>(std::count(moved_.begin(), moved_.end(), 1));
  const bool all = stale_ || 4 * num_moved > vars_.size();
  stale_ = false;
  if (all) {
    std::fill(dirty_.begin(), dirty_.end(), 1);
  } else {
    for (size_t v = 0; v < vars_.size(); ++v)
      if (moved_[v])
        for (Index a = slot_offsets_[v]; a < slot_offsets_[v + 1]; ++a) dirty_[slots_[a] / 8] = 1;
  }
  const size_t num_chunks = chunk_energy_.size();
  std::atomic<size_t> evaluated{0};
  parallel_chunks(hexes_.size(), kHexChunk, [&](size_t c, size_t lo, size_t hi) {
    size_t count = 0;
    for (size_t l = lo; l < hi; ++l) {
      if (!dirty_[l]) continue;
      dirty_[l] = 0;
      ++count;
      const Index h = hexes_[l];
      const HexBarrierValue r =
          hex_barrier_energy(nodes_, mesh_hexes_[h], inverse_sizes_[h],
                             soft_[l] ? soft_params_ : hard_params_, &hex_gradient_[l]);
      hex_energy_[l] = r.energy;
      trial_min_b_[l] = r.min_coefficient;
    }
    if (count == 0) return;  // the chunk's sums stand
    evaluated += count;
    double energy = 0;
    Index invalid = 0;
    for (size_t l = lo; l < hi; ++l) {
      energy += hex_energy_[l];
      invalid += trial_min_b_[l] > 0 ? 0 : 1;
    }
    chunk_energy_[c] = energy;
    chunk_invalid_[c] = invalid;
  });
  spent_ += static_cast<double>(evaluated.load());
  double energy = 0;
  num_invalid_ = 0;
  for (size_t c = 0; c < num_chunks; ++c) {
    energy += chunk_energy_[c];
    num_invalid_ += chunk_invalid_[c];
  }
  if (!std::isfinite(energy)) return std::numeric_limits<double>::infinity();
  parallel_chunks(vars_.size(), kNodeChunk, [&](size_t, size_t lo, size_t hi) {
    for (size_t v = lo; v < hi; ++v) {
      Vec3 g = Vec3::Zero();
      for (Index a = slot_offsets_[v]; a < slot_offsets_[v + 1]; ++a)
        g += hex_gradient_[slots_[a] / 8][slots_[a] % 8];
      const Vec3& n = normal_[v];
      g -= g.dot(n) * n;
      save(gradient, v, g);
    }
  });
  return energy;
}

void HexRegionEnergy::step(std::span<const double> x, std::span<const double> d, double t,
                           std::span<double> x_out) {
  parallel_chunks(vars_.size(), kNodeChunk, [&](size_t, size_t lo, size_t hi) {
    for (size_t v = lo; v < hi; ++v) {
      const Vec3 dv = load(d, v);
      if (dv == Vec3::Zero()) {  // not moving: not even re-projected (rounding)
        save(x_out, v, load(x, v));
        continue;
      }
      Vec3 p = load(x, v) + t * dv;
      if (sliding_[v]) {
        const ClosestPointIndex::Hit hit = surface_->index.closest(p, triangle_[v]);
        p = hit.point;
        triangle_[v] = hit.triangle;
        normal_[v] = surface_->triangle_normal(hit.triangle);
      }
      save(x_out, v, p);
    }
  });
}

bool HexRegionEnergy::shrink_blocked(std::span<double> d) {
  std::vector<std::uint8_t>& shrunk = shrunk_;
  parallel_chunks(vars_.size(), kNodeChunk, [&](size_t, size_t lo, size_t hi) {
    for (size_t v = lo; v < hi; ++v) {
      shrunk[v] = 0;
      for (Index a = slot_offsets_[v]; a < slot_offsets_[v + 1]; ++a) {
        const size_t l = slots_[a] / 8;
        if (!soft_[l] && !(trial_min_b_[l] > 0)) {
          const Vec3 dv = load(d, v);
          if (dv != Vec3::Zero()) {
            // Down to nothing once it is rounding-sized: the node then stays put.
            const Vec3 smaller = 0.25 * dv;
            save(d, v, smaller.norm() < 1e-6 * size_[v] ? Vec3::Zero() : smaller);
            shrunk[v] = 1;
          }
          break;
        }
      }
    }
  });
  return std::find(shrunk.begin(), shrunk.end(), 1) != shrunk.end();
}

void HexRegionEnergy::limit(std::span<double> d) {
  const bool walled = hard_params_.wall || hard_params_.eps == 0.0;
  parallel_chunks(vars_.size(), kNodeChunk, [&](size_t, size_t lo, size_t hi) {
    for (size_t v = lo; v < hi; ++v) {
      double radius = max_move_;
      if (walled) {
        for (Index a = slot_offsets_[v]; a < slot_offsets_[v + 1]; ++a) {
          const size_t l = slots_[a] / 8;
          if (!soft_[l]) radius = std::min(radius, wall_margin_ * std::max(current_min_b_[l], 0.0));
        }
      }
      radius *= size_[v];
      const Vec3 dv = load(d, v);
      const double len = dv.norm();
      if (len > radius) save(d, v, dv * (radius / len));
    }
  });
}

}  // namespace femesh

#include "femesh/mesh/untangle_hexes.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "femesh/core/hex_convention.hpp"
#include "femesh/mesh/node_hex_incidence.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"

namespace femesh {
namespace {

HexCorners hex_corners(const std::vector<Vec3>& x, const Hex& h) {
  HexCorners c;
  for (int k = 0; k < 8; ++k) c[k] = x[h[k]];
  return c;
}

// 1 / size^3 of a hex (size: its mean edge length), so hexes of all sizes weigh alike.
double inverse_volume_scale(const HexCorners& x) {
  double edge_sum = 0;
  for (const auto& e : hex::kEdges) edge_sum += (x[e[1]] - x[e[0]]).norm();
  const double size = edge_sum / 12;
  return size > 0 ? 1.0 / (size * size * size) : 1.0;
}

// The smallest Bernstein coefficient of det J, relative to the hex's size^3.
double scaled_jacobian_bound(const HexCorners& x) {
  return min_jacobian_bound(x) * inverse_volume_scale(x);
}

// The Bernstein coefficients around one node as affine functions of its
// displacement d: b(d) = value + grad . d, already divided by their hex's
// size^3 so hexes of all sizes weigh alike. Structure of arrays: scoring a
// trial position is one vectorized pass.
struct AffineSet {
  std::vector<double> value, gx, gy, gz;
  size_t size() const { return value.size(); }
  bool empty() const { return value.empty(); }
  void clear() {
    value.clear();
    gx.clear();
    gy.clear();
    gz.clear();
  }
  void add(double v, const Vec3& g) {
    value.push_back(v);
    gx.push_back(g.x());
    gy.push_back(g.y());
    gz.push_back(g.z());
  }
  double eval(size_t i, const Vec3& d) const {
    return value[i] + gx[i] * d.x() + gy[i] * d.y() + gz[i] * d.z();
  }
  Vec3 grad(size_t i) const { return {gx[i], gy[i], gz[i]}; }
  // Keeps the entries with keep(i), in order.
  template <class F>
  void filter(F&& keep) {
    size_t out = 0;
    for (size_t i = 0; i < size(); ++i) {
      if (!keep(i)) continue;
      value[out] = value[i];
      gx[out] = gx[i];
      gy[out] = gy[i];
      gz[out] = gz[i];
      ++out;
    }
    value.resize(out);
    gx.resize(out);
    gy.resize(out);
    gz.resize(out);
  }
};

// Ascent steps per visit: sweeps revisit a node, so a few steps each time
// spend the work where the neighbours have moved too.
constexpr int kAscentSteps = 8;

class NodeOptimizer {
 public:
  NodeOptimizer(HexMesh& mesh, const SurfaceConstraint* surface, const NodeHexIncidence& inc,
                double target)
      : mesh_(mesh), surface_(surface), inc_(inc), target_(target) {}

  // Moves node n to raise the worst of its corner determinants; true if it moved.
  bool optimize(Index n) {
    const bool on_surface = !mesh_.node_on_surface.empty() && mesh_.node_on_surface[n] != 0;
    if (on_surface && surface_ == nullptr) return false;
    gather(n);
    if (dets_.empty() || !(radius_ > 0)) return false;
    const Vec3 x0 = mesh_.nodes[n];
    const Vec3 normal = on_surface ? surface_->normal_at(x0) : Vec3::Zero();

    Vec3 d = Vec3::Zero();
    Score best = score(d);
    if (best.min >= target_) return false;
    double step = 0.25 * radius_;
    for (int it = 0; it < kAscentSteps; ++it) {
      Vec3 g = ascent_direction(d, best.min, normal);
      const double gn = g.norm();
      if (!(gn > 1e-14)) break;
      g /= gn;
      bool improved = false;
      for (double t = step; t > 1e-4 * radius_; t *= 0.5) {
        Vec3 trial = d + t * g;
        if (trial.norm() > radius_) trial *= radius_ / trial.norm();
        if (on_surface) {
          trial = surface_->closest(x0 + trial) - x0;
          if (trial.norm() > radius_) continue;  // outside the range the culling assumed
        }
        const Score m = score(trial);
        if (m.better_than(best)) {
          best = m;
          d = trial;
          step = std::min(2 * t, radius_);
          improved = true;
          break;
        }
      }
      if (!improved || best.min >= target_) break;
    }
    if (d == Vec3::Zero()) return false;
    mesh_.nodes[n] = x0 + d;
    return true;
  }

 private:
  void gather(Index n) {
    dets_.clear();
    const std::vector<Vec3>& x = mesh_.nodes;
    double incident_sum = 0;
    int num_incident = 0;
    for (Index a = inc_.offsets[n]; a < inc_.offsets[n + 1]; ++a) {
      const Hex& h = mesh_.hexes[inc_.slots[a] / 8];
      const HexCorners corners = hex_corners(x, h);
      const int local = static_cast<int>(std::find(h.begin(), h.end(), n) - h.begin());
      for (const auto& e : hex::kEdges) {
        if (e[0] == local || e[1] == local) {
          incident_sum += (corners[e[1]] - corners[e[0]]).norm();
          ++num_incident;
        }
      }
      const double inv_scale = inverse_volume_scale(corners);
      jacobian_bernstein(corners, local, value_, gradient_);
      double largest = 0;
      for (const Vec3& g : gradient_) largest = std::max(largest, g.squaredNorm());
      for (int q = 0; q < 27; ++q) {
        // Coefficients this node cannot change (its shape function vanishes
        // there) would only pin the minimum.
        if (gradient_[q].squaredNorm() <= 1e-24 * largest) continue;
        dets_.add(value_[q] * inv_scale, gradient_[q] * inv_scale);
      }
    }
    // Trust radius: a fraction of the mean incident edge, not of the shortest,
    // which is zero when projection has collapsed two nodes onto one point.
    radius_ = num_incident > 0 ? 0.3 * incident_sum / num_incident : 0.0;
    // Within the trust radius a coefficient ranges over value +- |grad| r.
    // One whose lowest value is above 0 and above the highest value the
    // minimum can take can never be non-positive or the minimum: drop it
    // (exact, and most of the 27 per hex go).
    double upper = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < dets_.size(); ++i)
      upper = std::min(upper, dets_.value[i] + dets_.grad(i).norm() * radius_);
    const double floor = std::max(0.0, upper);
    dets_.filter(
        [&](size_t i) { return dets_.value[i] - dets_.grad(i).norm() * radius_ <= floor; });
  }

  // The worst determinant and how many are <= 0, with the node displaced by d.
  struct Score {
    Index num_nonpositive = 0;
    double min = std::numeric_limits<double>::infinity();
    // Fewer folded corners first, then a better worst one: a move never
    // spreads a fold to a corner that was fine.
    bool better_than(const Score& o) const {
      return num_nonpositive < o.num_nonpositive ||
             (num_nonpositive == o.num_nonpositive && min > o.min);
    }
  };

  Score score(const Vec3& d) const {
    const double dx = d.x(), dy = d.y(), dz = d.z();
    const double* v = dets_.value.data();
    const double* gx = dets_.gx.data();
    const double* gy = dets_.gy.data();
    const double* gz = dets_.gz.data();
    // Four independent accumulators: the min is a dependency chain otherwise.
    constexpr double inf = std::numeric_limits<double>::infinity();
    double lo[4] = {inf, inf, inf, inf};
    Index bad[4] = {0, 0, 0, 0};
    const size_t n = dets_.size();
    size_t i = 0;
    for (; i + 4 <= n; i += 4) {
      for (int l = 0; l < 4; ++l) {
        const double b = v[i + l] + gx[i + l] * dx + gy[i + l] * dy + gz[i + l] * dz;
        lo[l] = b < lo[l] ? b : lo[l];
        bad[l] += b > 0 ? 0 : 1;
      }
    }
    for (; i < n; ++i) {
      const double b = v[i] + gx[i] * dx + gy[i] * dy + gz[i] * dz;
      lo[0] = b < lo[0] ? b : lo[0];
      bad[0] += b > 0 ? 0 : 1;
    }
    return {bad[0] + bad[1] + bad[2] + bad[3], std::min({lo[0], lo[1], lo[2], lo[3]})};
  }

  // Steepest ascent of the minimum at d: the point of smallest norm in the
  // convex hull of the gradients of the nearly active corners (an
  // epsilon-subgradient step, which does not zig-zag between two worst corners
  // the way the gradient of the single worst one does). Gilbert's algorithm;
  // gradients restricted to the tangent plane for a surface node.
  Vec3 ascent_direction(const Vec3& d, double current_min, const Vec3& normal) {
    active_.clear();
    const double band = 0.1 * std::max(std::abs(current_min), 1e-3) + 1e-3;
    for (size_t i = 0; i < dets_.size(); ++i) {
      if (dets_.eval(i, d) <= current_min + band) {
        Vec3 g = dets_.grad(i);
        g -= g.dot(normal) * normal;
        active_.push_back(g);
      }
    }
    if (active_.empty()) return Vec3::Zero();
    Vec3 p = active_[0];
    for (int it = 0; it < 60; ++it) {
      // The active gradient least aligned with p, then the closest point to
      // the origin on the segment from p to it.
      size_t worst = 0;
      double lowest = std::numeric_limits<double>::infinity();
      for (size_t k = 0; k < active_.size(); ++k) {
        const double v = active_[k].dot(p);
        if (v < lowest) {
          lowest = v;
          worst = k;
        }
      }
      const Vec3 q = active_[worst];
      const Vec3 pq = q - p;
      const double len2 = pq.squaredNorm();
      if (p.squaredNorm() - lowest <= 1e-12 * p.squaredNorm() || !(len2 > 0)) break;
      const double t = std::clamp(-p.dot(pq) / len2, 0.0, 1.0);
      p += t * pq;
    }
    return p;
  }

  std::vector<Vec3> active_;
  HexMesh& mesh_;
  const SurfaceConstraint* surface_;
  const NodeHexIncidence& inc_;
  double target_;
  AffineSet dets_;
  JacobianCoefficients value_{};
  std::array<Vec3, 27> gradient_{};
  double radius_ = 0;
};

}  // namespace

UntangleReport untangle_hexes(HexMesh& mesh, const SurfaceConstraint* surface,
                              const UntangleOptions& options) {
  UntangleReport report;
  // Each hex's state: inverted (a corner or the centre <= 0), below the
  // target, or fine. Only hexes around moved nodes change state, so after one
  // parallel pass over the mesh each sweep re-examines just those.
  enum : std::uint8_t { kFine = 0, kBelowTarget = 1, kInverted = 2 };
  auto classify = [&](const Hex& h) -> std::uint8_t {
    const double bound = scaled_jacobian_bound(hex_corners(mesh.nodes, h));
    return !(bound > 0) ? kInverted : (bound < options.target_scaled_det ? kBelowTarget : kFine);
  };
  const Index num_hexes = mesh.num_hexes();
  std::vector<std::uint8_t> state(static_cast<size_t>(num_hexes));
  tbb::parallel_for(tbb::blocked_range<Index>(0, num_hexes, 4096),
                    [&](const tbb::blocked_range<Index>& r) {
                      for (Index h = r.begin(); h != r.end(); ++h)
                        state[h] = classify(mesh.hexes[h]);
                    });
  auto count_inverted = [&] {
    return static_cast<Index>(std::count(state.begin(), state.end(), kInverted));
  };
  report.num_inverted_before = count_inverted();
  report.num_inverted_after = report.num_inverted_before;
  if (report.num_inverted_before == 0 || options.max_sweeps <= 0) return report;
  if (report.num_inverted_before > options.max_inverted_fraction * num_hexes) {
    report.skipped = true;  // folded too widely for local repair
    return report;
  }

  const NodeHexIncidence inc = node_hex_incidence(mesh.num_nodes(), mesh.hexes);
  NodeOptimizer optimizer(mesh, surface, inc, options.target_scaled_det);
  std::vector<std::uint8_t> queued(mesh.nodes.size(), 0), touched(state.size(), 0);
  std::vector<Index> queue, moved, changed;
  // Progress is judged over windows of sweeps: a window must cut the count
  // by a fixed fraction, so a mesh that improves by a percent a sweep (folded
  // beyond local repair) stops early instead of running for minutes.
  Index window_start_count = report.num_inverted_before;
  double visits = 0;
  for (int sweep = 0; sweep < options.max_sweeps; ++sweep) {
    const Index count = count_inverted();
    if (count == 0) break;
    if (sweep > 0 && sweep % options.progress_window == 0) {
      const double keep = window_start_count > options.many_inverted
                              ? options.min_window_reduction_many
                              : options.min_window_reduction;
      if (count > keep * window_start_count) break;
      window_start_count = count;
    }
    // The nodes of inverted and nearly inverted hexes (below the target), in
    // mesh order: lifting the near ones too leaves room to repair the others.
    queue.clear();
    for (Index h = 0; h < num_hexes; ++h) {
      if (state[h] == kFine) continue;
      for (Index n : mesh.hexes[h]) {
        if (!queued[n]) {
          queued[n] = 1;
          queue.push_back(n);
        }
      }
    }
    for (Index n : queue) queued[n] = 0;
    if (queue.empty()) break;
    report.num_sweeps = sweep + 1;
    moved.clear();
    for (Index n : queue)
      if (optimizer.optimize(n)) moved.push_back(n);
    report.num_node_moves += static_cast<Index>(moved.size());
    visits += static_cast<double>(queue.size());
    changed.clear();
    for (Index n : moved) {
      for (Index a = inc.offsets[n]; a < inc.offsets[n + 1]; ++a) {
        const Index h = inc.slots[a] / 8;
        if (!touched[h]) {
          touched[h] = 1;
          changed.push_back(h);
        }
      }
    }
    for (Index h : changed) {
      touched[h] = 0;
      state[h] = classify(mesh.hexes[h]);
    }
    if (moved.empty() || visits > options.max_moves_per_node * mesh.num_nodes()) break;
  }
  report.num_inverted_after = count_inverted();
  return report;
}

}  // namespace femesh

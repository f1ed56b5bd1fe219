#include "femesh/mesh/untangle_hexes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "femesh/blocks/hex_convention.hpp"

namespace femesh {
namespace {

double corner_det(const std::vector<Vec3>& x, const Hex& h, int c) {
  const auto& f = hex::kCornerFrames[c];
  const Vec3& o = x[h[c]];
  return (x[h[f[0]]] - o).cross(x[h[f[1]]] - o).dot(x[h[f[2]]] - o);
}

// Smallest corner determinant divided by the product of its 3 edge lengths.
double min_scaled_det(const std::vector<Vec3>& x, const Hex& h) {
  double m = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    const auto& f = hex::kCornerFrames[c];
    const Vec3& o = x[h[c]];
    const Vec3 a = x[h[f[0]]] - o, b = x[h[f[1]]] - o, d = x[h[f[2]]] - o;
    const double norm = a.norm() * b.norm() * d.norm();
    m = std::min(m, norm > 0 ? a.cross(b).dot(d) / norm : -1.0);
  }
  return m;
}

// The Jacobian determinant at the hex's centre, with node `n` at `xn`:
// det[du, dv, dw] of the mean edge vectors along the three axes (Verdict's
// hex Jacobian also looks at the centre, where a twisted hex can fold even
// with 8 positive corners). Also its gradient with respect to xn.
double centre_det(const std::vector<Vec3>& x, const Hex& h, Index n, const Vec3& xn, Vec3* grad) {
  auto at = [&](int c) -> const Vec3& { return h[c] == n ? xn : x[h[c]]; };
  Vec3 axis[3];
  Vec3 coeff = Vec3::Zero();  // d(axis a)/d(xn) = coeff[a] * identity
  for (int a = 0; a < 3; ++a) {
    axis[a] = Vec3::Zero();
    for (int e = 4 * a; e < 4 * a + 4; ++e) {
      const int c0 = hex::kEdges[e][0], c1 = hex::kEdges[e][1];
      axis[a] += 0.25 * (at(c1) - at(c0));
      if (h[c1] == n) coeff[a] += 0.25;
      if (h[c0] == n) coeff[a] -= 0.25;
    }
  }
  if (grad != nullptr) {
    *grad = coeff[0] * axis[1].cross(axis[2]) + coeff[1] * axis[2].cross(axis[0]) +
            coeff[2] * axis[0].cross(axis[1]);
  }
  return axis[0].cross(axis[1]).dot(axis[2]);
}

// Node-to-hex incidence in compressed rows.
struct Incidence {
  std::vector<Index> offsets, hexes;
};

Incidence node_hexes(Index num_nodes, const std::vector<Hex>& hexes) {
  Incidence inc;
  inc.offsets.assign(static_cast<size_t>(num_nodes) + 1, 0);
  for (const Hex& h : hexes)
    for (Index n : h) ++inc.offsets[n + 1];
  for (Index n = 0; n < num_nodes; ++n) inc.offsets[n + 1] += inc.offsets[n];
  inc.hexes.resize(inc.offsets.back());
  std::vector<Index> fill(inc.offsets.begin(), inc.offsets.end() - 1);
  for (Index h = 0; h < static_cast<Index>(hexes.size()); ++h)
    for (Index n : hexes[h]) inc.hexes[fill[n]++] = h;
  return inc;
}

// A corner determinant as an affine function of one node's displacement d:
// det(d) = value + grad . d (exact, since det is linear in each of its nodes).
struct AffineDet {
  double value;
  Vec3 grad;
  double inv_scale;  // 1 / size^3 of the hex, so hexes of all sizes weigh alike
  double eval(const Vec3& d) const { return (value + grad.dot(d)) * inv_scale; }
};

class NodeOptimizer {
 public:
  NodeOptimizer(HexMesh& mesh, const SurfaceConstraint* surface, const Incidence& inc,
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
    for (int it = 0; it < 40; ++it) {
      Vec3 g = ascent_direction(d, best.min, normal);
      const double gn = g.norm();
      if (!(gn > 1e-14)) break;
      g /= gn;
      bool improved = false;
      for (double t = step; t > 1e-4 * radius_; t *= 0.5) {
        Vec3 trial = d + t * g;
        if (trial.norm() > radius_) trial *= radius_ / trial.norm();
        if (on_surface) trial = surface_->closest(x0 + trial) - x0;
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
    centres_.clear();
    node_ = n;
    x0_ = mesh_.nodes[n];
    const std::vector<Vec3>& x = mesh_.nodes;
    double incident_sum = 0;
    int num_incident = 0;
    for (Index a = inc_.offsets[n]; a < inc_.offsets[n + 1]; ++a) {
      const Hex& h = mesh_.hexes[inc_.hexes[a]];
      double edge_sum = 0;
      for (const auto& e : hex::kEdges) {
        const double len = (x[h[e[1]]] - x[h[e[0]]]).norm();
        edge_sum += len;
        if (h[e[0]] == n || h[e[1]] == n) {
          incident_sum += len;
          ++num_incident;
        }
      }
      const double size = edge_sum / 12;
      const double inv_scale = size > 0 ? 1.0 / (size * size * size) : 1.0;
      centres_.push_back({inc_.hexes[a], inv_scale});
      for (int c = 0; c < 8; ++c) {
        const auto& f = hex::kCornerFrames[c];
        const Vec3& o = x[h[c]];
        const Vec3 p = x[h[f[0]]] - o, q = x[h[f[1]]] - o, r = x[h[f[2]]] - o;
        Vec3 grad;
        if (h[c] == n) {
          grad = -(q.cross(r) + r.cross(p) + p.cross(q));
        } else if (h[f[0]] == n) {
          grad = q.cross(r);
        } else if (h[f[1]] == n) {
          grad = r.cross(p);
        } else if (h[f[2]] == n) {
          grad = p.cross(q);
        } else {
          continue;
        }
        dets_.push_back({p.cross(q).dot(r), grad, inv_scale});
      }
    }
    // Trust radius: a fraction of the mean incident edge, not of the shortest,
    // which is zero when projection has collapsed two nodes onto one point.
    radius_ = num_incident > 0 ? 0.3 * incident_sum / num_incident : 0.0;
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
    Score s;
    auto add = [&s](double v) {
      s.min = std::min(s.min, v);
      if (!(v > 0)) ++s.num_nonpositive;
    };
    for (const AffineDet& a : dets_) add(a.eval(d));
    for (const Centre& c : centres_) {
      add(centre_det(mesh_.nodes, mesh_.hexes[c.hex], node_, x0_ + d, nullptr) * c.inv_scale);
    }
    return s;
  }

  // Steepest ascent of the minimum at d: the point of smallest norm in the
  // convex hull of the gradients of the nearly active corners (an
  // epsilon-subgradient step, which does not zig-zag between two worst corners
  // the way the gradient of the single worst one does). Gilbert's algorithm;
  // gradients restricted to the tangent plane for a surface node.
  Vec3 ascent_direction(const Vec3& d, double current_min, const Vec3& normal) {
    active_.clear();
    const double band = 0.1 * std::max(std::abs(current_min), 1e-3) + 1e-3;
    for (const AffineDet& a : dets_) {
      if (a.eval(d) <= current_min + band) {
        Vec3 g = a.inv_scale * a.grad;
        g -= g.dot(normal) * normal;
        active_.push_back(g);
      }
    }
    for (const Centre& c : centres_) {
      Vec3 g;
      const double v =
          centre_det(mesh_.nodes, mesh_.hexes[c.hex], node_, x0_ + d, &g) * c.inv_scale;
      if (v <= current_min + band) {
        g *= c.inv_scale;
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
  struct Centre {
    Index hex;
    double inv_scale;
  };
  std::vector<Centre> centres_;
  Index node_ = 0;
  Vec3 x0_ = Vec3::Zero();
  HexMesh& mesh_;
  const SurfaceConstraint* surface_;
  const Incidence& inc_;
  double target_;
  std::vector<AffineDet> dets_;
  double radius_ = 0;
};

}  // namespace

UntangleReport untangle_hexes(HexMesh& mesh, const SurfaceConstraint* surface,
                              const UntangleOptions& options) {
  UntangleReport report;
  auto inverted = [&](const Hex& h) {
    for (int c = 0; c < 8; ++c)
      if (corner_det(mesh.nodes, h, c) <= 0) return true;
    return centre_det(mesh.nodes, h, -1, Vec3::Zero(), nullptr) <= 0;
  };
  auto count_inverted = [&] {
    return static_cast<Index>(std::count_if(mesh.hexes.begin(), mesh.hexes.end(), inverted));
  };
  report.num_inverted_before = count_inverted();
  report.num_inverted_after = report.num_inverted_before;
  if (report.num_inverted_before == 0 || options.max_sweeps <= 0) return report;
  if (report.num_inverted_before > options.max_inverted_fraction * mesh.num_hexes()) {
    report.skipped = true;  // folded too widely for local repair
    return report;
  }

  const Incidence inc = node_hexes(mesh.num_nodes(), mesh.hexes);
  NodeOptimizer optimizer(mesh, surface, inc, options.target_scaled_det);
  std::vector<std::uint8_t> queued(mesh.nodes.size(), 0);
  std::vector<Index> queue;
  Index best_count = report.num_inverted_before;
  double visits = 0;
  int stagnant = 0;
  for (int sweep = 0; sweep < options.max_sweeps; ++sweep) {
    // The nodes of inverted and nearly inverted hexes (below the target):
    // lifting the near ones too leaves room to repair the inverted ones.
    queue.clear();
    std::fill(queued.begin(), queued.end(), 0);
    Index count = 0;
    for (const Hex& h : mesh.hexes) {
      const bool bad = inverted(h);
      count += bad ? 1 : 0;
      if (!bad && min_scaled_det(mesh.nodes, h) >= options.target_scaled_det) continue;
      for (Index n : h) {
        if (!queued[n]) {
          queued[n] = 1;
          queue.push_back(n);
        }
      }
    }
    if (count == 0) break;
    if (count < best_count) {
      best_count = count;
      stagnant = 0;
    } else if (++stagnant >= options.max_stagnant_sweeps) {
      break;
    }
    if (queue.empty()) break;
    report.num_sweeps = sweep + 1;
    Index moves = 0;
    for (Index n : queue) moves += optimizer.optimize(n) ? 1 : 0;
    report.num_node_moves += moves;
    visits += static_cast<double>(queue.size());
    if (moves == 0 || visits > options.max_moves_per_node * mesh.num_nodes()) break;
  }
  report.num_inverted_after = count_inverted();
  return report;
}

}  // namespace femesh

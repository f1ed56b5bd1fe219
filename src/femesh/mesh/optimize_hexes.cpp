#include "femesh/mesh/optimize_hexes.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>

#include "femesh/core/error.hpp"
#include "femesh/core/hex_convention.hpp"
#include "femesh/mesh/hex_region_energy.hpp"
#include "femesh/mesh/hex_submesh.hpp"
#include "femesh/mesh/hexes_within_rings.hpp"

namespace femesh {
namespace {

HexCorners corners_of(const std::vector<Vec3>& x, const Hex& h) {
  HexCorners c;
  for (int k = 0; k < 8; ++k) c[k] = x[h[k]];
  return c;
}

// Validity and scaled Jacobian of every hex, kept up to date pass by pass.
struct HexStates {
  std::vector<double> min_coefficient;  // smallest Bernstein coefficient / (h_u h_v h_w)
  std::vector<double> scaled_jacobian;  // Verdict's, -1 when degenerate

  void update(const HexMesh& mesh, const std::vector<HexInverseSizes>& inverse_size,
              const std::vector<Index>& which) {
    tbb::parallel_for(tbb::blocked_range<size_t>(0, which.size(), 1024),
                      [&](const tbb::blocked_range<size_t>& r) {
                        for (size_t i = r.begin(); i != r.end(); ++i) {
                          const Index h = which[i];
                          const HexBarrierValue v =
                              hex_validity(mesh.nodes, mesh.hexes[h], inverse_size[h]);
                          min_coefficient[h] = v.min_coefficient;
                          scaled_jacobian[h] = v.min_scaled_jacobian;
                        }
                      });
  }
};

struct Summary {
  Index invalid = 0;
  double min_sj = 0, mean_sj = 0;
};

// In index order: the same sums at any thread count.
Summary summarize(const HexStates& s) {
  Summary r;
  const size_t n = s.scaled_jacobian.size();
  if (n == 0) return r;
  r.min_sj = std::numeric_limits<double>::infinity();
  double sum = 0;
  for (size_t h = 0; h < n; ++h) {
    r.invalid += s.min_coefficient[h] > 0 ? 0 : 1;
    r.min_sj = std::min(r.min_sj, s.scaled_jacobian[h]);
    sum += s.scaled_jacobian[h];
  }
  r.mean_sj = sum / static_cast<double>(n);
  return r;
}

// Whether at least 9 in 10 hexes have an axis at least kElongatedFrom times
// as long as their middle one: a grid meant to be anisotropic (the femur at
// --divisions 20: 93 to 100 % in every run of the pipeline), where box
// targets keep the cells' shape. Elsewhere an elongated hex is a defect (a
// stretched corner or layer hex) or one of many but not all (the default
// femur: 67 to 74 %; the phalanx's O-grid shell: 56 %) that a box target would
// keep or stretch further, at the cost of the worst hex and the shortest edge
// (both bones' pinned rows fail with boxes), so there every target is a cube.
bool is_elongated_grid(const HexMesh& mesh) {
  const Index n = mesh.num_hexes();
  std::atomic<Index> elongated{0};
  tbb::parallel_for(tbb::blocked_range<Index>(0, n, 4096), [&](const tbb::blocked_range<Index>& r) {
    Index count = 0;
    for (Index h = r.begin(); h != r.end(); ++h) {
      count += hex_is_elongated(hex_axis_mean_edges(corners_of(mesh.nodes, mesh.hexes[h]))) ? 1 : 0;
    }
    elongated += count;
  });
  return 10 * elongated.load() >= 9 * n;
}

// Per hex: how many of its faces have all four corners on the surface.
std::vector<std::uint8_t> faces_on_surface(const HexMesh& mesh) {
  std::vector<std::uint8_t> count(mesh.hexes.size(), 0);
  if (mesh.node_on_surface.empty()) return count;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, mesh.hexes.size(), 4096),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t h = r.begin(); h != r.end(); ++h) {
                        const Hex& hex = mesh.hexes[h];
                        for (const auto& face : hex::kFaces) {
                          bool on = true;
                          for (int c : face) on = on && mesh.node_on_surface[hex[c]] == 1;
                          count[h] += on ? 1 : 0;
                        }
                      }
                    });
  return count;
}

// Whether a valid hex may seed the improvement region (OptimizeOptions::improve_max_surface_faces).
bool seeds_improvement(const std::vector<std::uint8_t>& faces_on, Index h, int max_faces) {
  return faces_on.empty() || faces_on[h] <= max_faces;
}

double chi(double d, double eps) { return 0.5 * (d + std::sqrt(eps * eps + d * d)); }

// Garanzha et al.'s update: the next eps makes chi(worst, eps) a fraction
// (1 - sigma) of what it was, sigma the pass's relative energy decrease (at
// least 0.1), so eps shrinks fast while passes make progress and gently when
// they stall.
double next_eps(double eps, double worst, double energy_before, double energy_after) {
  const double sigma = std::max(1.0 - energy_after / energy_before, 0.1);
  const double mu = (1.0 - sigma) * chi(worst, eps);
  if (worst < mu) return 2.0 * std::sqrt(mu * (mu - worst));
  return 0.5 * eps;
}

class Optimizer {
 public:
  Optimizer(HexMesh& mesh, const SurfaceConstraint* surface, const std::vector<std::uint8_t>& fixed,
            const OptimizeOptions& options)
      : mesh_(mesh), surface_(surface), options_(options) {
    const Index num_nodes = mesh.num_nodes();
    inc_ = node_hex_incidence(num_nodes, mesh.hexes);
    movable_.assign(static_cast<size_t>(num_nodes), 1);
    sliding_.assign(static_cast<size_t>(num_nodes), 0);
    for (Index n = 0; n < num_nodes; ++n) {
      if (!fixed.empty() && fixed[n]) movable_[n] = 0;
      if (!mesh.node_on_surface.empty() && mesh.node_on_surface[n] == 1) {
        if (surface == nullptr) {
          movable_[n] = 0;
        } else {
          sliding_[n] = 1;
        }
      }
    }
    // Reference sizes from the start, fixed for the whole run, so energies of
    // successive passes measure the same thing: per local axis in a grid of
    // cells elongated on purpose (along a long bone), so that such a cell's
    // own box is its target, not a cube it would be pushed towards
    // (hex_target_inverse_sizes: never thinner than wide, so a crushed hex
    // is still pushed to open); cubes in every other mesh.
    const Index num_hexes = mesh.num_hexes();
    inverse_size_.resize(static_cast<size_t>(num_hexes));
    const double anisotropy = is_elongated_grid(mesh) ? options.target_anisotropy : 1.0;
    tbb::parallel_for(
        tbb::blocked_range<Index>(0, num_hexes, 1024), [&](const tbb::blocked_range<Index>& r) {
          for (Index h = r.begin(); h != r.end(); ++h)
            inverse_size_[h] =
                hex_target_inverse_sizes(corners_of(mesh.nodes, mesh.hexes[h]), anisotropy);
        });
    // A hex without length: a cube of the mean size of the others.
    double sum = 0;
    Index count = 0;
    for (const HexInverseSizes& s : inverse_size_)
      if (s[0] > 0) sum += 3.0 / (s[0] + s[1] + s[2]), ++count;
    const double fallback = count > 0 ? count / sum : 1.0;
    for (HexInverseSizes& s : inverse_size_)
      if (!(s[0] > 0)) s = {fallback, fallback, fallback};
    states_.min_coefficient.resize(static_cast<size_t>(num_hexes));
    states_.scaled_jacobian.resize(static_cast<size_t>(num_hexes));
    std::vector<Index> all(static_cast<size_t>(num_hexes));
    for (Index h = 0; h < num_hexes; ++h) all[h] = h;
    states_.update(mesh, inverse_size_, all);
    // A hex invalid at the start has no shape to keep (its edges say where
    // the fold put its corners, e.g. one stretched, its neighbour crushed):
    // its target is the cube of its mean edge, as with one size per hex.
    std::vector<Index> cubes;
    for (Index h = 0; h < num_hexes; ++h) {
      if (states_.min_coefficient[h] > 0) continue;
      const double m = hex_mean_edge(corners_of(mesh.nodes, mesh.hexes[h]));
      if (m > 0) inverse_size_[h] = {1.0 / m, 1.0 / m, 1.0 / m}, cubes.push_back(h);
    }
    states_.update(mesh, inverse_size_, cubes);
    if (options.improve_max_surface_faces < 6) faces_on_surface_ = faces_on_surface(mesh);
  }

  const HexStates& states() const { return states_; }

  void untangle(OptimizeReport& report) {
    Summary s = summarize(states_);
    if (s.invalid == 0 || options_.max_passes <= 0) return;
    int rings = options_.untangle_rings;
    int stall = 0;
    double eps = -1;
    std::vector<std::uint8_t> soft(states_.min_coefficient.size(), 0);
    double budget = work_budget(options_.untangle_work);
    for (int pass = 0; pass < options_.max_passes && s.invalid > 0 && budget > 0; ++pass) {
      std::vector<Index> seeds;
      for (Index h = 0; h < mesh_.num_hexes(); ++h)
        if (!(states_.min_coefficient[h] > 0)) seeds.push_back(h);
      HexRegionEnergy problem = make_problem(hexes_within_rings(seeds, rings, mesh_.hexes, inc_));
      if (problem.num_variables() == 0) break;
      std::vector<double> x = problem.start();
      // The soft hexes: the invalid ones. Every other hex is behind the
      // wall and stays valid, so no pass adds an invalid hex.
      double worst = std::numeric_limits<double>::infinity();
      for (Index h : problem.energy_hexes()) {
        soft[h] = states_.min_coefficient[h] > 0 ? 0 : 1;
        if (soft[h]) worst = std::min(worst, states_.min_coefficient[h]);
      }
      problem.set_soft(soft);
      // The first eps from the worst coefficient, as in Garanzha et al.'s
      // reference code: comparable to the folds to be undone.
      if (eps < 0) eps = std::sqrt(1e-6 + 0.04 * std::pow(std::min(worst, 0.0), 2));
      // Every hex sees Garanzha et al.'s regularised energy; the valid ones
      // are also behind the wall.
      const HexBarrierParams soft_params{.eps = eps, .volume_weight = options_.volume_weight};
      HexBarrierParams walled = hard_params();
      walled.eps = std::max(walled.eps, eps);
      problem.set_params(soft_params, walled);
      problem.set_stop_when_valid(true);
      const LbfgsReport lr = run(problem, x, options_.max_iterations, budget, report);
      ++report.untangle_passes;
      report.final_eps = eps;
      states_.update(mesh_, inverse_size_, problem.energy_hexes());
      for (Index h : problem.energy_hexes()) soft[h] = 0;
      const Summary after = summarize(states_);
      if (after.invalid == 0) break;
      worst = std::numeric_limits<double>::infinity();
      for (Index h : problem.energy_hexes()) worst = std::min(worst, states_.min_coefficient[h]);
      eps = next_eps(eps, worst, lr.energy_before, lr.energy_after);
      // Progress: at least 1 in 20 of the invalid hexes repaired (one when
      // there are few), else the pass counts as a stall.
      const Index wanted = std::max<Index>(1, s.invalid / 20);
      if (s.invalid - after.invalid >= wanted) {
        stall = 0;
      } else if (++stall >= options_.stall_passes) {
        // Stuck: let more of the mesh move, up to the limit.
        stall = 0;
        if (rings < 0 || rings >= options_.max_rings) break;
        rings = std::min(2 * std::max(rings, 1), options_.max_rings);
      }
      s = after;
    }
  }

  void improve(OptimizeReport& report) {
    // Only on a valid mesh (improve_max_surface_faces): where hexes are left
    // invalid, the improvement around the flat hexes too is what the
    // fallbacks' first build is judged by (measured: the femur's 0.36 fell to
    // 0.06 without it).
    const bool skip_flat =
        options_.improve_max_surface_faces < 6 && summarize(states_).invalid == 0;
    double budget = work_budget(options_.improve_work);
    for (int pass = 0; pass < options_.improve_passes && budget > 0; ++pass) {
      const Summary s = summarize(states_);
      // Hexes that untangling left invalid are left alone (their nodes are
      // held): pushing them further would only spoil their neighbours. The
      // floor is the worst scaled Jacobian of the valid hexes.
      double floor = std::numeric_limits<double>::infinity();
      std::vector<Index> seeds;
      for (Index h = 0; h < mesh_.num_hexes(); ++h) {
        const bool valid = states_.min_coefficient[h] > 0;
        if (valid) floor = std::min(floor, states_.scaled_jacobian[h]);
        if (valid && states_.scaled_jacobian[h] < options_.improve_below &&
            (!skip_flat ||
             seeds_improvement(faces_on_surface_, h, options_.improve_max_surface_faces)))
          seeds.push_back(h);
      }
      if (seeds.empty()) return;
      HexRegionEnergy problem =
          make_problem(hexes_within_rings(seeds, options_.improve_rings, mesh_.hexes, inc_), true);
      if (problem.num_variables() == 0) return;
      std::vector<Vec3> original;
      original.reserve(problem.variables().size());
      for (Index n : problem.variables()) original.push_back(mesh_.nodes[n]);
      std::vector<double> x = problem.start();
      problem.set_params(hard_params(), hard_params());
      run(problem, x, options_.improve_iterations, budget, report);
      ++report.improve_passes;
      states_.update(mesh_, inverse_size_, problem.energy_hexes());
      report.nodes_put_back += roll_back(problem, original, floor);
      const Summary after = summarize(states_);
      if (after.min_sj - s.min_sj < 1e-3 && after.mean_sj - s.mean_sj < 1e-4) return;
    }
  }

 private:
  double work_budget(double work) const {
    return std::max(work * mesh_.num_hexes(), options_.min_work);
  }

  HexBarrierParams hard_params() const {
    return {.eps = options_.barrier_eps, .volume_weight = options_.volume_weight, .wall = true};
  }

  // A node of a valid hex that is flat to rounding (e.g. a corner whose
  // three edges lie on a flat patch of the surface): any move may flip the
  // sign of that corner at random, so behind the wall it would block every
  // step. It is held instead, which keeps the hex as it is.
  // With hold_invalid, so is a node of an invalid hex.
  bool held(Index n, bool hold_invalid) const {
    for (Index a = inc_.offsets[n]; a < inc_.offsets[n + 1]; ++a) {
      const double b = states_.min_coefficient[inc_.slots[a] / 8];
      if (b > 0 ? b < options_.flat_below : hold_invalid) return true;
    }
    return false;
  }

  HexRegionEnergy make_problem(const std::vector<Index>& region, bool hold_invalid = false) {
    std::vector<Index> vars = corners_of_hexes(region, mesh_.hexes, movable_);
    std::erase_if(vars, [&](Index n) { return held(n, hold_invalid); });
    std::vector<std::uint8_t> sliding(vars.size());
    for (size_t v = 0; v < vars.size(); ++v) sliding[v] = sliding_[vars[v]];
    HexRegionEnergy problem(mesh_.nodes, mesh_.hexes, inc_, inverse_size_, std::move(vars),
                            std::move(sliding), surface_, options_.max_move, options_.wall_margin);
    return problem;
  }

  // One pass: L-BFGS within what is left of the phase's budget, which it spends.
  LbfgsReport run(HexRegionEnergy& problem, std::vector<double>& x, int max_iterations,
                  double& budget, OptimizeReport& report) {
    report.max_region_hexes =
        std::max(report.max_region_hexes, static_cast<Index>(problem.energy_hexes().size()));
    problem.set_budget(budget);
    const LbfgsOptions lbfgs{.max_iterations = max_iterations, .memory = options_.lbfgs_memory};
    LbfgsReport lr;
    if (options_.edge_bounds != nullptr && !options_.edge_bounds->empty()) {
      // The bounded edges as a wall too (edge_length_bounds.hpp).
      const EdgeLengthGuard guard(*options_.edge_bounds, mesh_.nodes);
      EdgeBoundedProblem bounded(problem, guard, problem.variables(), mesh_.nodes);
      lr = minimize_lbfgs(bounded, x, lbfgs);
    } else {
      lr = minimize_lbfgs(problem, x, lbfgs);
    }
    problem.store(x);  // trial positions may be left in the nodes
    budget -= problem.hex_evaluations();
    report.hex_evaluations += problem.hex_evaluations();
    report.iterations += lr.iterations;
    report.evaluations += lr.evaluations;
    return lr;
  }

  // Puts back the nodes of every hex that the pass left invalid or below the
  // floor (the worst scaled Jacobian of the valid hexes before it), and of
  // the hexes that this makes bad, until none is: the improvement is kept
  // wherever it is one, and the worst valid hex never gets worse. Invalid
  // hexes have all their nodes held, so they never count. Ends at the latest
  // when every node is back. Returns the number of nodes put back.
  Index roll_back(const HexRegionEnergy& problem, const std::vector<Vec3>& original, double floor) {
    const std::vector<Index>& vars = problem.variables();
    auto bad = [&](Index h) {
      return !(states_.min_coefficient[h] > 0) || states_.scaled_jacobian[h] < floor;
    };
    std::vector<Index> worse;
    for (Index h : problem.energy_hexes())
      if (bad(h)) worse.push_back(h);
    std::vector<std::uint8_t> back(vars.size(), 0), seen(static_cast<size_t>(mesh_.num_hexes()), 0);
    std::vector<Index> touched;
    Index num_back = 0;
    while (!worse.empty()) {
      touched.clear();
      for (Index h : worse)
        for (Index n : mesh_.hexes[h]) {
          const auto it = std::lower_bound(vars.begin(), vars.end(), n);
          if (it == vars.end() || *it != n) continue;
          const size_t v = static_cast<size_t>(it - vars.begin());
          if (back[v]) continue;
          back[v] = 1;
          ++num_back;
          mesh_.nodes[n] = original[v];
          for (Index a = inc_.offsets[n]; a < inc_.offsets[n + 1]; ++a) {
            const Index g = inc_.slots[a] / 8;
            if (!seen[g]) {
              seen[g] = 1;
              touched.push_back(g);
            }
          }
        }
      for (Index g : touched) seen[g] = 0;
      std::sort(touched.begin(), touched.end());
      states_.update(mesh_, inverse_size_, touched);
      worse.clear();
      for (Index g : touched)
        if (bad(g)) worse.push_back(g);
    }
    return num_back;
  }

  HexMesh& mesh_;
  const SurfaceConstraint* surface_;
  const OptimizeOptions& options_;
  NodeHexIncidence inc_;
  std::vector<std::uint8_t> movable_, sliding_;
  std::vector<HexInverseSizes> inverse_size_;  // per hex, from the start
  HexStates states_;
  std::vector<std::uint8_t> faces_on_surface_;  // per hex, if improve_max_surface_faces < 6
};

void check_input(const HexMesh& mesh, const std::vector<std::uint8_t>& fixed) {
  const size_t n = mesh.nodes.size();
  if (!fixed.empty() && fixed.size() != n)
    throw InputError("optimize_hexes", fmt::format("{} fixed flags for {} nodes", fixed.size(), n));
  if (!mesh.node_on_surface.empty() && mesh.node_on_surface.size() != n)
    throw InputError("optimize_hexes", fmt::format("{} node_on_surface flags for {} nodes",
                                                   mesh.node_on_surface.size(), n));
  for (size_t h = 0; h < mesh.hexes.size(); ++h)
    for (Index v : mesh.hexes[h])
      if (v < 0 || static_cast<size_t>(v) >= n)
        throw InputError(fmt::format("hex {}", h), fmt::format("names node {} of {}", v, n));
}

}  // namespace

namespace {

// The whole run on `mesh` (or a submesh of it); `scale`: the work limits'
// hexes per hex of this mesh (the whole mesh's count over this one's, so a
// submesh gets the budget the whole mesh would).
void run_optimizer(HexMesh& mesh, const SurfaceConstraint* surface,
                   const std::vector<std::uint8_t>& fixed, const OptimizeOptions& options,
                   double scale, OptimizeReport& report, Summary& before, Summary& after,
                   double& sum_before, double& sum_after) {
  OptimizeOptions scaled = options;
  scaled.untangle_work *= scale;
  scaled.improve_work *= scale;
  Optimizer optimizer(mesh, surface, fixed, scaled);
  before = summarize(optimizer.states());
  sum_before = before.mean_sj * static_cast<double>(mesh.num_hexes());
  optimizer.untangle(report);
  optimizer.improve(report);
  after = summarize(optimizer.states());
  sum_after = after.mean_sj * static_cast<double>(mesh.num_hexes());
}

// Meshes below this many hexes are optimized whole: the region would save
// little.
constexpr Index kRegionFrom = 20000;

}  // namespace

OptimizeReport optimize_hexes(HexMesh& mesh, const SurfaceConstraint* surface,
                              const std::vector<std::uint8_t>& fixed,
                              const OptimizeOptions& given) {
  OptimizeOptions options = given;
  // Every hex may seed from kRegionFrom hexes (improve_max_surface_faces): on
  // the 80^3 sphere, leaving its edge hexes to the layer halved the pre-layer
  // run's work but raised the runs' after it from 10.7 M hex evaluations to
  // 15.1 M (more hexes below 0.5 after the layer's).
  if (mesh.num_hexes() >= kRegionFrom) options.improve_max_surface_faces = 6;
  const auto start = std::chrono::steady_clock::now();
  check_input(mesh, fixed);
  OptimizeReport report;
  if (mesh.hexes.empty()) return report;
  auto finish = [&](const Summary& before, const Summary& after) {
    report.invalid_before = before.invalid;
    report.min_scaled_jacobian_before = before.min_sj;
    report.mean_scaled_jacobian_before = before.mean_sj;
    report.invalid_after = after.invalid;
    report.min_scaled_jacobian_after = after.min_sj;
    report.mean_scaled_jacobian_after = after.mean_sj;
    report.seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return report;
  };
  Summary before, after;
  double sum_before = 0, sum_after = 0;
  const Index num_hexes = mesh.num_hexes();
  const bool bounded = options.untangle_rings >= 0 && options.improve_rings >= 0;
  if (!bounded || num_hexes < kRegionFrom) {
    run_optimizer(mesh, surface, fixed, options, 1.0, report, before, after, sum_before, sum_after);
    return finish(before, after);
  }
  // Only where the damage is: one checking pass over every hex, then the
  // passes on the hexes near the invalid ones and those below improve_below,
  // as a mesh of their own whose border nodes stay (hex_submesh.hpp). Every
  // pass's region lies within max(max_rings, improve_rings) rings of them,
  // and the submesh has two rings more, so each variable sees all its hexes.
  HexStates all;
  all.min_coefficient.resize(static_cast<size_t>(num_hexes));
  all.scaled_jacobian.resize(static_cast<size_t>(num_hexes));
  tbb::parallel_for(tbb::blocked_range<Index>(0, num_hexes, 1024),
                    [&](const tbb::blocked_range<Index>& r) {
                      for (Index h = r.begin(); h != r.end(); ++h) {
                        const HexCorners x = corners_of(mesh.nodes, mesh.hexes[h]);
                        const double size = hex_mean_edge(x);
                        const HexBarrierValue v = hex_validity(x, size > 0 ? 1.0 / size : 1.0);
                        all.min_coefficient[h] = v.min_coefficient;
                        all.scaled_jacobian[h] = v.min_scaled_jacobian;
                      }
                    });
  before = summarize(all);
  std::vector<std::uint8_t> valid(static_cast<size_t>(num_hexes));
  for (Index h = 0; h < num_hexes; ++h) valid[h] = all.min_coefficient[h] > 0;
  const bool untangles = before.invalid > 0 && options.max_passes > 0;
  const double below = options.improve_passes > 0 ? options.improve_below : -2.0;
  const int rings = std::max(untangles ? std::max(options.max_rings, options.untangle_rings) : 0,
                             options.improve_rings) +
                    2;
  const NodeHexIncidence incidence = node_hex_incidence(mesh.num_nodes(), mesh.hexes);
  std::vector<Index> region =
      region_below(all.scaled_jacobian, untangles ? valid : std::vector<std::uint8_t>{}, below,
                   rings, mesh.hexes, incidence);
  if (region.empty()) return finish(before, before);
  if (2 * region.size() > static_cast<size_t>(num_hexes)) {
    run_optimizer(mesh, surface, fixed, options, 1.0, report, before, after, sum_before, sum_after);
    return finish(before, after);
  }
  HexSubmesh sub = extract_hex_submesh(mesh, incidence, region, fixed);
  Summary sub_before, sub_after;
  double sub_sum_before = 0, sub_sum_after = 0;
  OptimizeOptions sub_options = options;
  EdgeLengthBounds sub_bounds;
  if (options.edge_bounds != nullptr) {
    sub_bounds = bounds_in_submesh(*options.edge_bounds, sub.node_of, mesh.num_nodes());
    sub_options.edge_bounds = &sub_bounds;
  }
  run_optimizer(sub.mesh, surface, sub.fixed, sub_options,
                static_cast<double>(num_hexes) / static_cast<double>(region.size()), report,
                sub_before, sub_after, sub_sum_before, sub_sum_after);
  write_back(sub, mesh);
  // The hexes outside the region did not change.
  Summary outside;
  outside.min_sj = std::numeric_limits<double>::infinity();
  double outside_sum = 0;
  for (Index h = 0, q = 0; h < num_hexes; ++h) {
    if (q < static_cast<Index>(region.size()) && region[q] == h) {
      ++q;
      continue;
    }
    outside.invalid += valid[h] ? 0 : 1;
    outside.min_sj = std::min(outside.min_sj, all.scaled_jacobian[h]);
    outside_sum += all.scaled_jacobian[h];
  }
  after.invalid = outside.invalid + sub_after.invalid;
  after.min_sj = std::min(outside.min_sj, sub_after.min_sj);
  after.mean_sj = (outside_sum + sub_sum_after) / static_cast<double>(num_hexes);
  return finish(before, after);
}

}  // namespace femesh

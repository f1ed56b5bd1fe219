#include "femesh/mesh/guarded_smoothing.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <optional>

#include "femesh/core/error.hpp"
#include "femesh/core/hex_convention.hpp"
#include "femesh/mesh/hex_submesh.hpp"
#include "femesh/mesh/node_adjacency.hpp"
#include "femesh/mesh/node_hex_incidence.hpp"
#include "femesh/mesh/sharp_edges.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"

namespace femesh {

namespace {

// The scaled Jacobian at corner c (-1 if an edge there has length 0).
double corner_scaled_jacobian(const std::vector<Vec3>& x, const Hex& h, int c) {
  const auto& f = hex::kCornerFrames[c];
  const Vec3& o = x[h[c]];
  const Vec3 a = x[h[f[0]]] - o, b = x[h[f[1]]] - o, d = x[h[f[2]]] - o;
  const double norm = a.norm() * b.norm() * d.norm();
  return norm > 0 ? a.cross(b).dot(d) / norm : -1.0;
}

}  // namespace

double hex_scaled_jacobian(const std::vector<Vec3>& x, const Hex& h) {
  double m = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) m = std::min(m, corner_scaled_jacobian(x, h, c));
  return m;
}

double mesh_min_scaled_jacobian(const HexMesh& mesh) {
  return tbb::parallel_deterministic_reduce(
      tbb::blocked_range<size_t>(0, mesh.hexes.size(), 4096),
      std::numeric_limits<double>::infinity(),
      [&](const tbb::blocked_range<size_t>& r, double m) {
        for (size_t h = r.begin(); h != r.end(); ++h)
          m = std::min(m, hex_scaled_jacobian(mesh.nodes, mesh.hexes[h]));
        return m;
      },
      [](double a, double b) { return std::min(a, b); });
}

namespace {

bool proven_valid(const std::vector<Vec3>& x, const Hex& h) {
  HexCorners c;
  for (int k = 0; k < 8; ++k) c[k] = x[h[k]];
  return min_jacobian_bound(c) > 0;
}

// guarded_smooth on the poor region only (GuardedSmoothOptions::region_below).
GuardedSmoothReport guarded_smooth_region(HexMesh& mesh, const SurfaceConstraint* surface,
                                          const std::vector<std::uint8_t>& fixed,
                                          const GuardedSmoothOptions& options) {
  std::vector<double> sj(mesh.hexes.size());
  tbb::parallel_for(tbb::blocked_range<size_t>(0, mesh.hexes.size(), 4096),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t h = r.begin(); h != r.end(); ++h)
                        sj[h] = hex_scaled_jacobian(mesh.nodes, mesh.hexes[h]);
                    });
  GuardedSmoothReport report;
  report.min_scaled_jacobian_before = *std::min_element(sj.begin(), sj.end());
  report.min_scaled_jacobian_after = report.min_scaled_jacobian_before;
  const NodeHexIncidence incidence = node_hex_incidence(mesh.num_nodes(), mesh.hexes);
  const std::vector<Index> region =
      region_below(sj, {}, options.region_below, options.region_rings, mesh.hexes, incidence);
  if (region.empty()) return report;
  HexSubmesh sub = extract_hex_submesh(mesh, incidence, region, fixed);
  GuardedSmoothOptions whole = options;
  whole.region_below = std::numeric_limits<double>::infinity();
  EdgeLengthBounds sub_bounds;
  if (options.edge_bounds != nullptr) {
    sub_bounds = bounds_in_submesh(*options.edge_bounds, sub.node_of, mesh.num_nodes());
    whole.edge_bounds = &sub_bounds;
  }
  const GuardedSmoothReport r = guarded_smooth(sub.mesh, surface, sub.fixed, whole);
  write_back(sub, mesh);
  // Hexes outside the region did not change.
  double outside = std::numeric_limits<double>::infinity();
  for (size_t h = 0, q = 0; h < sj.size(); ++h) {
    if (q < region.size() && region[q] == static_cast<Index>(h)) {
      ++q;
      continue;
    }
    outside = std::min(outside, sj[h]);
  }
  report.sweeps = r.sweeps;
  report.moves = r.moves;
  report.search_moves = r.search_moves;
  report.tries = r.tries;
  report.min_scaled_jacobian_after = std::min(outside, r.min_scaled_jacobian_after);
  report.region_hexes = static_cast<Index>(region.size());
  return report;
}

}  // namespace

GuardedSmoothReport guarded_smooth(HexMesh& mesh, const SurfaceConstraint* surface,
                                   const std::vector<std::uint8_t>& fixed,
                                   const GuardedSmoothOptions& options) {
  if (options.sweeps < 0) throw InputError("guarded smoothing", "sweeps must be >= 0");
  if (options.sweeps > 0 && !mesh.hexes.empty() && std::isfinite(options.region_below))
    return guarded_smooth_region(mesh, surface, fixed, options);
  GuardedSmoothReport report;
  report.region_hexes = mesh.num_hexes();
  report.min_scaled_jacobian_before = report.min_scaled_jacobian_after =
      mesh.hexes.empty() ? 0.0 : mesh_min_scaled_jacobian(mesh);
  if (options.sweeps == 0 || mesh.hexes.empty()) return report;
  const Index num_nodes = mesh.num_nodes();
  auto on_surface = [&](Index n) {
    return !mesh.node_on_surface.empty() && mesh.node_on_surface[n] != 0;
  };
  std::vector<Index> free_nodes;
  for (Index n = 0; n < num_nodes; ++n) {
    if (!fixed.empty() && fixed[n]) continue;
    if (on_surface(n) && surface == nullptr) continue;
    free_nodes.push_back(n);
  }
  const NodeAdjacency edges = hex_edge_adjacency(num_nodes, mesh.hexes);
  const NodeHexIncidence incidence = node_hex_incidence(num_nodes, mesh.hexes);
  const NodeAdjacency around = hex_node_adjacency(num_nodes, mesh.hexes);
  const auto classes = colour_classes(around, free_nodes);
  std::vector<std::uint8_t> moved_flag(free_nodes.size(), 0);
  const EdgeLengthGuard guard(options.edge_bounds ? *options.edge_bounds : EdgeLengthBounds{},
                              mesh.nodes);

  // The worst scaled Jacobian around node n, and whether a hex there that is
  // in `was_valid` order stays proven valid.
  // A move of n changes only the corners whose frame has n in it (4 of a
  // hex's 8): the others' minimum per hex is taken once per node (`still`,
  // if n has at most kStill hexes) and each trial measures only the 4, the
  // same minimum for half the work.
  constexpr Index kStill = 32;
  using Still = std::array<double, kStill>;
  auto moves_with = [&](const Hex& h, int c, Index n) {
    const auto& f = hex::kCornerFrames[c];
    return h[c] == n || h[f[0]] == n || h[f[1]] == n || h[f[2]] == n;
  };
  auto take_still = [&](Index n, Still& still) {
    if (incidence.degree(n) > kStill) return false;
    for (Index s = incidence.offsets[n], k = 0; s < incidence.offsets[n + 1]; ++s, ++k) {
      const Hex& h = mesh.hexes[incidence.slots[s] / 8];
      double m = std::numeric_limits<double>::infinity();
      for (int c = 0; c < 8; ++c)
        if (!moves_with(h, c, n)) m = std::min(m, corner_scaled_jacobian(mesh.nodes, h, c));
      still[k] = m;
    }
    return true;
  };
  auto local_min = [&](Index n, const Still* still) {
    double m = std::numeric_limits<double>::infinity();
    for (Index s = incidence.offsets[n], k = 0; s < incidence.offsets[n + 1]; ++s, ++k) {
      const Hex& h = mesh.hexes[incidence.slots[s] / 8];
      if (still == nullptr) {
        m = std::min(m, hex_scaled_jacobian(mesh.nodes, h));
        continue;
      }
      m = std::min(m, (*still)[k]);
      for (int c = 0; c < 8; ++c)
        if (moves_with(h, c, n)) m = std::min(m, corner_scaled_jacobian(mesh.nodes, h, c));
    }
    return m;
  };
  auto validity = [&](Index n, std::uint32_t& mask) {
    mask = 0;
    int k = 0;
    for (Index s = incidence.offsets[n]; s < incidence.offsets[n + 1]; ++s, ++k)
      if (k < 32 && proven_valid(mesh.nodes, mesh.hexes[incidence.slots[s] / 8])) mask |= 1u << k;
  };

  // The worst hexes: a pattern search that maximises the local minimum
  // directly (the max-min of Freitag and Plassmann's optimization-based
  // smoothing), where the Laplacian's target need not help: steps of 1/4,
  // 1/16 and 1/64 of the mean edge along each direction, each trial put
  // where `place` says; the best trial that raises the local minimum wins.
  auto pattern_search = [&](Index n, const Vec3& x0, double before,
                            const std::array<Vec3, 40>& dirs, int num_dirs, double length,
                            const auto& place, const auto& allowed, const Still* still) {
    for (double step : {0.25, 0.0625, 0.015625}) {
      double best = before;
      Vec3 best_x = x0;
      for (int d = 0; d < num_dirs; ++d) {
        const Vec3 trial = place(x0 + step * length * dirs[d]);
        if (trial == x0) continue;
        // The scaled Jacobian first: it is cheaper than proving validity.
        mesh.nodes[n] = trial;
        const double m = local_min(n, still);
        if (m > best && allowed(trial)) best = m, best_x = trial;
      }
      mesh.nodes[n] = best_x;
      if (best_x != x0) return true;
    }
    return false;
  };

  // Off the surface: to and from every neighbour, and the axes. On it (below)
  // only where every hex around is valid: next to invalid hexes, sliding
  // moves folded boundary quads over each other, even when no corner of a
  // boundary face could turn over (the CT femur's volume grew by 1-4 %, and
  // no bone lost an invalid hex for good).
  auto search_worst = [&](Index n, const Vec3& x0, double before, const auto& allowed,
                          const Still* still) {
    std::array<Vec3, 40> dirs;
    int num_dirs = 0;
    double length = 0;
    int count = 0;
    for (Index a = edges.offsets[n]; a < edges.offsets[n + 1] && num_dirs + 2 <= 34; ++a) {
      const Vec3 e = mesh.nodes[edges.neighbours[a]] - x0;
      const double len = e.norm();
      if (len == 0) continue;
      length += len;
      ++count;
      dirs[num_dirs++] = e / len;
      dirs[num_dirs++] = -e / len;
    }
    for (int axis = 0; axis < 3; ++axis) {
      dirs[num_dirs++] = Vec3::Unit(axis);
      dirs[num_dirs++] = -Vec3::Unit(axis);
    }
    if (count == 0) return false;
    return pattern_search(
        n, x0, before, dirs, num_dirs, length / count, [](const Vec3& x) { return x; }, allowed,
        still);
  };

  // The same search for a surface node, in its tangent plane (to and from
  // every surface neighbour, and two tangent axes), each trial put back on
  // the surface by its closest point: with options.surface_search, and only
  // where every hex around the node is proven valid (the folds of the comment
  // above were next to invalid hexes). A node on a sharp edge searches along
  // the edge only, and one where sharp edges meet stays (sharp_edges.hpp).
  std::optional<SharpEdges> sharp;
  if (surface != nullptr) sharp.emplace(*surface);
  // Whether a trial's closest point `hit` has left the node's place: off the
  // sharp edge it was on, or (off one) past a crease, onto a triangle turned
  // more than 45 degrees from the node's (normal).
  auto left_place = [&](const ClosestPointIndex::Hit& hit, bool on_edge, const Vec3& normal) {
    return on_edge ? sharp->locate(hit.point, hit.triangle).place == SharpEdges::Place::off
                   : sharp->normal(hit.triangle).dot(normal) < SharpEdges::kCos45;
  };
  auto search_on_surface = [&](Index n, const Vec3& x0, double before, const auto& allowed,
                               const Still* still) {
    const auto at = surface->index.closest(x0);
    const SharpEdges::Location where = sharp->locate(at.point, at.triangle);
    if (where.place == SharpEdges::Place::pinned) return false;
    const bool on_edge = where.place == SharpEdges::Place::on_edge;
    const Vec3 normal = sharp->normal(at.triangle);
    std::array<Vec3, 40> dirs;
    int num_dirs = 0;
    double length = 0;
    int count = 0;
    auto add = [&](Vec3 d) {
      d -= d.dot(normal) * normal;
      const double len = d.norm();
      if (len > 0 && num_dirs < 40) dirs[num_dirs++] = d / len;
    };
    for (Index a = edges.offsets[n]; a < edges.offsets[n + 1] && num_dirs + 2 <= 36; ++a) {
      const Index m = edges.neighbours[a];
      if (!on_surface(m)) continue;
      const Vec3 e = mesh.nodes[m] - x0;
      length += e.norm();
      ++count;
      if (!on_edge) add(e), add(-e);
    }
    if (count == 0 || normal.isZero()) return false;
    if (on_edge) {
      dirs[num_dirs++] = where.direction;
      dirs[num_dirs++] = -where.direction;
    } else {
      const Vec3 t1 = normal.unitOrthogonal(), t2 = normal.cross(t1);
      add(t1), add(-t1), add(t2), add(-t2);
    }
    // A trial that has crossed a crease, or left the edge it was on (cutting
    // its corner), stays where it was.
    auto place = [&](const Vec3& x) {
      const auto hit = surface->index.closest(x, at.triangle);
      return left_place(hit, on_edge, normal) ? x0 : hit.point;
    };
    return pattern_search(n, x0, before, dirs, num_dirs, length / count, place, allowed, still);
  };

  // One node's step: 0 if it stays, 1 for a Laplacian move, 2 for a search's.
  auto step_node = [&](Index n) -> std::uint8_t {
    const bool slide = on_surface(n);
    Vec3 mean = Vec3::Zero();
    int count = 0;
    for (Index a = edges.offsets[n]; a < edges.offsets[n + 1]; ++a) {
      const Index m = edges.neighbours[a];
      if (slide && !on_surface(m)) continue;
      mean += mesh.nodes[m];
      ++count;
    }
    if (count == 0) return 0;
    const Vec3 x0 = mesh.nodes[n];
    Still still_corners;
    const Still* still = take_still(n, still_corners) ? &still_corners : nullptr;
    const double before = local_min(n, still);
    const bool worst = options.search_below > 0 && before < options.search_below;
    const bool search = worst && (!slide || options.surface_search);
    if (!search && options.search_only) return 0;
    // A trial position is allowed if every hex proven valid at x0 stays so
    // (x0's validity found at the first trial that needs it: proving validity
    // costs more than the scaled Jacobian).
    std::uint32_t valid_before = 0, valid_after = 0;
    bool have_before = false;
    auto allowed = [&](const Vec3& trial) {
      if (!have_before) {
        mesh.nodes[n] = x0;
        validity(n, valid_before);
        have_before = true;
      }
      if (!guard.admits_at(mesh.nodes, n, trial)) return false;
      mesh.nodes[n] = trial;
      validity(n, valid_after);
      return (valid_after & valid_before) == valid_before;
    };
    if (search && slide) {
      validity(n, valid_before);
      have_before = true;
      const Index around = incidence.offsets[n + 1] - incidence.offsets[n];
      const std::uint32_t all = around >= 32 ? ~0u : (1u << around) - 1;
      if (valid_before != all) return 0;
      return search_on_surface(n, x0, before, allowed, still) ? 2 : 0;
    }
    if (search) return search_worst(n, x0, before, allowed, still) ? 2 : 0;
    Vec3 move = mean / count - x0;
    ClosestPointIndex::Hit at{};
    Vec3 normal = Vec3::Zero();
    bool on_edge = false;
    if (slide) {
      // As in the search: a node on a sharp edge moves along it only (and
      // must stay on one), one where sharp edges meet stays, and a move that
      // lands past a crease does not count (sharp_edges.hpp).
      at = surface->index.closest(x0);
      const SharpEdges::Location where = sharp->locate(at.point, at.triangle);
      if (where.place == SharpEdges::Place::pinned) return 0;
      on_edge = where.place == SharpEdges::Place::on_edge;
      normal = sharp->normal(at.triangle);
      move = on_edge ? Vec3(move.dot(where.direction) * where.direction)
                     : Vec3(move - move.dot(normal) * normal);
    }
    for (double t : {1.0, 0.5, 0.25}) {
      Vec3 trial = x0 + t * move;
      if (slide) {
        const auto hit = surface->index.closest(trial, at.triangle);
        if (left_place(hit, on_edge, normal)) continue;
        trial = hit.point;
      }
      mesh.nodes[n] = trial;
      if (local_min(n, still) >= before && allowed(trial)) return trial != x0 ? 1 : 0;
      mesh.nodes[n] = x0;
    }
    return 0;
  };

  // A node's step depends only on its own position and those of the nodes
  // it shares a hex with (and its bounded edges' other ends): where none of
  // them has moved since the node was last tried, it would stay again, so it
  // is not tried. Later sweeps cost what still moves, not the whole region;
  // the result is the same. Times count colour classes over all sweeps;
  // nodes of one class share no hex, so none reads a time another writes.
  const std::int64_t never = -1;
  std::vector<std::int64_t> moved_at(num_nodes, never);
  std::vector<std::int64_t> tried_at(free_nodes.size(), never);
  std::vector<std::uint8_t> tried(free_nodes.size(), 0);  // in this sweep
  auto changed_since = [&](Index n, std::int64_t t) {
    for (Index a = around.offsets[n]; a < around.offsets[n + 1]; ++a)
      if (moved_at[around.neighbours[a]] > t) return true;
    if (!guard.empty())
      for (Index m : guard.others(n))
        if (moved_at[m] > t) return true;
    return false;
  };
  std::int64_t now = 0;
  for (int sweep = 0; sweep < options.sweeps; ++sweep) {
    for (const std::vector<size_t>& cls : classes) {
      tbb::parallel_for(tbb::blocked_range<size_t>(0, cls.size(), 64),
                        [&](const tbb::blocked_range<size_t>& r) {
                          for (size_t q = r.begin(); q != r.end(); ++q) {
                            const size_t k = cls[q];
                            const Index n = free_nodes[k];
                            if (tried_at[k] != never && !changed_since(n, tried_at[k])) {
                              moved_flag[k] = 0;
                              tried[k] = 0;
                              continue;
                            }
                            tried[k] = 1;
                            moved_flag[k] = step_node(n);
                            // A node that moved is tried again next sweep.
                            tried_at[k] = moved_flag[k] != 0 ? never : now;
                            if (moved_flag[k] != 0) moved_at[n] = now;
                          }
                        });
      ++now;
    }
    report.sweeps = sweep + 1;
    report.tries += static_cast<Index>(std::count(tried.begin(), tried.end(), 1));
    const Index searched = static_cast<Index>(std::count(moved_flag.begin(), moved_flag.end(), 2));
    const Index moves =
        searched + static_cast<Index>(std::count(moved_flag.begin(), moved_flag.end(), 1));
    report.moves += moves;
    report.search_moves += searched;
    if (moves == 0) break;
  }
  report.min_scaled_jacobian_after = mesh_min_scaled_jacobian(mesh);
  return report;
}

}  // namespace femesh

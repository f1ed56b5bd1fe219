// See restore_validity.hpp.
#include "femesh/mesh/restore_validity.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "femesh/mesh/node_hex_incidence.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"

namespace femesh {
namespace {

HexCorners corners_of(const HexMesh& m, Index h) {
  HexCorners x;
  for (int c = 0; c < 8; ++c) x[c] = m.nodes[m.hexes[h][c]];
  return x;
}

// The smallest Bernstein coefficient of det J over the mean edge cubed.
double relative_bound(const HexCorners& x) {
  double edge = 0;
  for (int e = 0; e < 12; ++e) edge += (x[hex::kEdges[e][1]] - x[hex::kEdges[e][0]]).norm();
  edge /= 12;
  const double size3 = edge * edge * edge;
  return size3 > 0 ? min_jacobian_bound(x) / size3 : -1.0;
}

std::vector<Index> invalid_hexes(const HexMesh& m) {
  std::vector<std::uint8_t> bad(m.hexes.size(), 0);
  tbb::parallel_for(Index{0}, m.num_hexes(),
                    [&](Index h) { bad[h] = !(min_jacobian_bound(corners_of(m, h)) > 0); });
  std::vector<Index> out;
  for (Index h = 0; h < m.num_hexes(); ++h)
    if (bad[h]) out.push_back(h);
  return out;
}

}  // namespace

RestoreValidityReport restore_validity(HexMesh& mesh, const SurfaceConstraint& surface,
                                       const OptimizeOptions& untangle,
                                       const RestoreValidityOptions& options) {
  RestoreValidityReport r;
  const std::vector<Index> bad = invalid_hexes(mesh);
  r.invalid_before = r.invalid_after = static_cast<Index>(bad.size());
  if (bad.empty() || mesh.node_on_surface.size() != mesh.nodes.size()) return r;
  r.ran = true;
  const NodeHexIncidence inc = node_hex_incidence(mesh.num_nodes(), mesh.hexes);

  // The region: the invalid hexes' nodes, grown by node rings.
  std::vector<std::uint8_t> in_region(mesh.nodes.size(), 0);
  std::vector<Index> frontier;
  for (Index h : bad)
    for (Index n : mesh.hexes[h])
      if (!in_region[n]) {
        in_region[n] = 1;
        frontier.push_back(n);
      }
  for (int ring = 0; ring < options.release_rings; ++ring) {
    std::vector<Index> next;
    for (Index n : frontier)
      for (Index a = inc.offsets[n]; a < inc.offsets[n + 1]; ++a)
        for (Index m : mesh.hexes[inc.slots[a] / 8])
          if (!in_region[m]) {
            in_region[m] = 1;
            next.push_back(m);
          }
    frontier = std::move(next);
  }
  std::vector<Index> released;
  for (Index n = 0; n < mesh.num_nodes(); ++n)
    if (in_region[n] && mesh.node_on_surface[n]) released.push_back(n);
  r.nodes_released = static_cast<Index>(released.size());

  // 1. Untangle with the released nodes free.
  const std::vector<std::uint8_t> on_surface = mesh.node_on_surface;
  for (Index n : released) mesh.node_on_surface[n] = 0;
  OptimizeOptions o = untangle;
  o.improve_passes = 0;
  r.untangle = optimize_hexes(mesh, &surface, {}, o);
  mesh.node_on_surface = on_surface;

  // 2. Back towards the surface, as far as the hexes around each node allow.
  auto local_ok = [&](Index n, const std::vector<double>& before) {
    for (Index a = inc.offsets[n], q = 0; a < inc.offsets[n + 1]; ++a, ++q) {
      // A valid hex stays above the floor (or what it had); an invalid one gets no worse.
      const double b = relative_bound(corners_of(mesh, inc.slots[a] / 8));
      const double need = before[q] > 0 ? std::min(before[q], options.floor) : before[q];
      if (!(b >= need) || (before[q] > 0 && !(b > 0))) return false;
    }
    return true;
  };
  const double on = 1e-9 * surface.surface.bounds().diagonal();
  std::vector<double> before;
  for (int sweep = 0; sweep < options.pull_sweeps; ++sweep) {
    bool moved = false;
    for (Index n : released) {
      const Vec3 x = mesh.nodes[n];
      const auto hit = surface.index.closest(x);
      if (hit.distance_squared <= on * on) continue;
      before.clear();
      for (Index a = inc.offsets[n]; a < inc.offsets[n + 1]; ++a)
        before.push_back(relative_bound(corners_of(mesh, inc.slots[a] / 8)));
      double t = 1;
      for (int b = 0; b <= options.bisections; ++b, t *= 0.5) {
        mesh.nodes[n] = t == 1 ? hit.point : Vec3(x + t * (hit.point - x));
        if (local_ok(n, before)) break;
        mesh.nodes[n] = x;
      }
      moved = moved || mesh.nodes[n] != x;
    }
    if (!moved) break;
  }
  for (Index n : released) {
    const double d2 = surface.index.closest(mesh.nodes[n]).distance_squared;
    if (d2 > on * on) {
      ++r.nodes_off_surface;
      r.max_off_surface = std::max(r.max_off_surface, std::sqrt(d2));
    }
  }
  r.invalid_after = static_cast<Index>(invalid_hexes(mesh).size());
  return r;
}

}  // namespace femesh

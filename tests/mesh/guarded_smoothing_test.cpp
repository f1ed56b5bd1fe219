// Quality-guarded smoothing never lowers the minimum scaled Jacobian, keeps
// a valid mesh valid, keeps surface nodes on the surface and fixed nodes put.
#include "femesh/mesh/guarded_smoothing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <random>

#include "femesh/mesh/block_grid.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"
#include "femesh/surface/read_surface.hpp"

namespace femesh {
namespace {

const std::filesystem::path kData = FEMESH_SHARED_DATA;

HexMesh jittered_grid(int n, double amount, unsigned seed) {
  const BlockGrid g{{n, n, n}};
  HexMesh m;
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> d(-amount, amount);
  m.nodes.resize(g.num_nodes());
  for (Index k = 0; k < g.nk(); ++k)
    for (Index j = 0; j < g.nj(); ++j)
      for (Index i = 0; i < g.ni(); ++i) {
        Vec3 x(i, j, k);
        if (!g.on_boundary(i, j, k)) x += Vec3(d(rng), d(rng), d(rng));
        m.nodes[g.node(i, j, k)] = x;
      }
  for (Index k = 0; k < n; ++k)
    for (Index j = 0; j < n; ++j)
      for (Index i = 0; i < n; ++i) m.hexes.push_back(g.hex(i, j, k, false));
  m.node_on_surface.assign(m.nodes.size(), 0);
  return m;
}

double mean_scaled_jacobian(const HexMesh& m) {
  double s = 0;
  for (const Hex& h : m.hexes) s += hex_scaled_jacobian(m.nodes, h);
  return s / m.num_hexes();
}

TEST(MeshGuardedSmoothing, NeverLowersTheMinimumAndImprovesTheMean) {
  for (unsigned seed : {1u, 2u, 3u}) {
    HexMesh m = jittered_grid(8, 0.3, seed);  // every node free
    const double mean_before = mean_scaled_jacobian(m);
    const GuardedSmoothReport r = guarded_smooth(m, nullptr, {}, {.sweeps = 20});
    EXPECT_GE(r.min_scaled_jacobian_after, r.min_scaled_jacobian_before);
    EXPECT_GT(mean_scaled_jacobian(m), mean_before);
    EXPECT_GT(r.moves, 0);
  }
}

TEST(MeshGuardedSmoothing, FixedNodesStayAndAValidMeshStaysValid) {
  HexMesh m = jittered_grid(6, 0.25, 7);
  std::vector<std::uint8_t> fixed(m.nodes.size(), 0);
  const BlockGrid g{{6, 6, 6}};
  for (Index n : g.boundary_nodes()) fixed[n] = 1;
  const std::vector<Vec3> before = m.nodes;
  auto valid = [&] {
    for (const Hex& h : m.hexes) {
      HexCorners c;
      for (int k = 0; k < 8; ++k) c[k] = m.nodes[h[k]];
      if (!(min_jacobian_bound(c) > 0)) return false;
    }
    return true;
  };
  ASSERT_TRUE(valid());
  const GuardedSmoothReport r = guarded_smooth(m, nullptr, fixed, {.sweeps = 10});
  EXPECT_TRUE(valid());
  EXPECT_GE(r.min_scaled_jacobian_after, r.min_scaled_jacobian_before);
  for (Index n : g.boundary_nodes()) EXPECT_EQ(m.nodes[n], before[n]);
}

// With region_below, only the hexes near the poor ones move: every node of a
// hex farther than region_rings rings from them stays bit for bit, the
// minimum does not fall, and the poor hexes still gain; a mesh with nothing
// below the threshold is left as it is.
TEST(MeshGuardedSmoothing, RegionBelowMovesOnlyNearThePoorHexes) {
  HexMesh m = jittered_grid(12, 0.05, 5);
  // One badly placed node near a corner of the grid.
  const BlockGrid g{{12, 12, 12}};
  m.nodes[g.node(2, 2, 2)] += Vec3(0.45, 0.4, 0.35);
  const std::vector<Vec3> before = m.nodes;
  std::vector<double> sj(m.hexes.size());
  for (size_t h = 0; h < sj.size(); ++h) sj[h] = hex_scaled_jacobian(m.nodes, m.hexes[h]);
  const double worst = *std::min_element(sj.begin(), sj.end());
  ASSERT_LT(worst, 0.5);
  const GuardedSmoothReport r =
      guarded_smooth(m, nullptr, {}, {.sweeps = 10, .region_below = 0.5, .region_rings = 1});
  EXPECT_GT(r.region_hexes, 0);
  EXPECT_LT(r.region_hexes, m.num_hexes() / 4);
  EXPECT_GT(r.min_scaled_jacobian_after, worst);
  EXPECT_DOUBLE_EQ(r.min_scaled_jacobian_after, mesh_min_scaled_jacobian(m));
  // Nodes of no hex within 2 rings of the poor ones (1 ring, plus the ring
  // whose nodes are held) did not move.
  Index far_moved = 0, near_moved = 0;
  for (Index k = 0; k <= 12; ++k)
    for (Index j = 0; j <= 12; ++j)
      for (Index i = 0; i <= 12; ++i) {
        const Index n = g.node(i, j, k);
        const bool moved = m.nodes[n] != before[n];
        const bool far = std::max({std::abs(i - 2), std::abs(j - 2), std::abs(k - 2)}) > 4;
        (far ? far_moved : near_moved) += moved;
      }
  EXPECT_EQ(far_moved, 0);
  EXPECT_GT(near_moved, 0);
  // Nothing below the threshold: one pass of checking, no move.
  const std::vector<Vec3> settled = m.nodes;
  const GuardedSmoothReport none =
      guarded_smooth(m, nullptr, {}, {.sweeps = 10, .region_below = r.min_scaled_jacobian_after});
  EXPECT_EQ(none.region_hexes, 0);
  EXPECT_EQ(none.moves, 0);
  EXPECT_EQ(m.nodes, settled);
}

// After the first sweep a node is tried again only if a node of one of its
// hexes has moved since its last try (the others would stay): the same
// result, bit for bit, as sweeps run one call at a time (each call tries
// every node), at a fraction of the tries where few nodes move.
TEST(MeshGuardedSmoothing, LaterSweepsTryOnlyNodesNearAMoveWithTheSameResult) {
  const BlockGrid g{{12, 12, 12}};
  HexMesh start = jittered_grid(12, 0.05, 5);
  start.nodes[g.node(3, 3, 3)] += Vec3(0.45, 0.4, 0.35);
  start.nodes[g.node(8, 7, 8)] += Vec3(-0.4, 0.35, -0.3);
  std::vector<std::uint8_t> fixed(start.nodes.size(), 0);
  for (Index n : g.boundary_nodes()) fixed[n] = 1;
  const Index free = start.num_nodes() - static_cast<Index>(g.boundary_nodes().size());
  const GuardedSmoothOptions search{.sweeps = 10, .search_below = 0.6, .search_only = true};
  const GuardedSmoothOptions laplacian{.sweeps = 6};
  for (const GuardedSmoothOptions& o : {search, laplacian}) {
    HexMesh once = start, stepwise = start;
    const GuardedSmoothReport r = guarded_smooth(once, nullptr, fixed, o);
    GuardedSmoothOptions one = o;
    one.sweeps = 1;
    Index moves = 0;
    for (int s = 0; s < o.sweeps; ++s) {
      const GuardedSmoothReport step = guarded_smooth(stepwise, nullptr, fixed, one);
      EXPECT_EQ(step.tries, free);
      moves += step.moves;
      if (step.moves == 0) break;
    }
    ASSERT_GT(r.moves, 0);
    EXPECT_EQ(r.moves, moves);
    EXPECT_EQ(once.nodes, stepwise.nodes);
    EXPECT_GE(r.tries, free);  // the first sweep tries every node
    EXPECT_LE(r.tries, static_cast<Index>(r.sweeps) * free);
    if (o.search_only) EXPECT_LT(r.tries, 2 * free) << r.sweeps << " sweeps";
  }
}

// The pattern search maximises the worst hex around a node directly: on a
// jittered grid it raises the minimum to about its threshold (and no
// further: nodes above it stay), moves nothing it must not, and keeps every
// hex valid.
TEST(MeshGuardedSmoothing, SearchRaisesTheWorstHexesToItsThreshold) {
  const BlockGrid g{{8, 8, 8}};
  const HexMesh start = jittered_grid(8, 0.25, 4);
  std::vector<std::uint8_t> fixed(start.nodes.size(), 0);
  for (Index n : g.boundary_nodes()) fixed[n] = 1;
  HexMesh search = start, none = start;
  const GuardedSmoothReport b = guarded_smooth(
      search, nullptr, fixed, {.sweeps = 10, .search_below = 0.6, .search_only = true});
  ASSERT_GT(b.min_scaled_jacobian_before, 0);
  EXPECT_GT(b.min_scaled_jacobian_after, b.min_scaled_jacobian_before + 0.05);
  EXPECT_GT(b.min_scaled_jacobian_after, 0.55);
  EXPECT_LT(b.min_scaled_jacobian_after, 0.9);
  EXPECT_EQ(b.search_moves, b.moves);
  EXPECT_GT(b.moves, 0);
  for (Index n : g.boundary_nodes()) EXPECT_EQ(search.nodes[n], start.nodes[n]);
  for (const Hex& h : search.hexes) {
    HexCorners c;
    for (int k = 0; k < 8; ++k) c[k] = search.nodes[h[k]];
    EXPECT_GT(min_jacobian_bound(c), 0);
  }
  // Search only, with no threshold: nothing moves.
  const GuardedSmoothReport c =
      guarded_smooth(none, nullptr, fixed, {.sweeps = 3, .search_only = true});
  EXPECT_EQ(c.moves, 0);
  EXPECT_EQ(none.nodes, start.nodes);
}

// A 6 x 6 x 6 grid of unit cubes whose top face (z = 6) lies on a square of
// two triangles; the top face's inner nodes are on the surface and shaken in
// its plane, every other node fixed.
struct TopOnPlane {
  TriangleSurface plane;
  HexMesh mesh;
  std::vector<std::uint8_t> fixed;
};

TopOnPlane top_on_plane(double amount) {
  TopOnPlane t;
  t.plane.points = {Vec3(-1, -1, 6), Vec3(7, -1, 6), Vec3(7, 7, 6), Vec3(-1, 7, 6)};
  t.plane.triangles = {Tri{0, 1, 2}, Tri{0, 2, 3}};
  t.mesh = jittered_grid(6, 0, 1);
  const BlockGrid g{{6, 6, 6}};
  t.fixed.assign(t.mesh.nodes.size(), 1);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> d(-amount, amount);
  for (Index j = 0; j <= 6; ++j)
    for (Index i = 0; i <= 6; ++i) {
      const Index n = g.node(i, j, 6);
      t.mesh.node_on_surface[n] = 1;
      if (i == 0 || j == 0 || i == 6 || j == 6) continue;
      t.fixed[n] = 0;
      t.mesh.nodes[n] += Vec3(d(rng), d(rng), 0);
    }
  return t;
}

TEST(MeshGuardedSmoothing, SurfaceSearchSlidesTheWorstSurfaceNodesOnTheSurface) {
  TopOnPlane t = top_on_plane(0.3);
  const ClosestPointIndex index(t.plane);
  const SurfaceConstraint surface{t.plane, index};
  const HexMesh start = t.mesh;
  // Without surface_search the surface nodes do not search: nothing moves.
  GuardedSmoothReport r = guarded_smooth(t.mesh, &surface, t.fixed,
                                         {.sweeps = 5, .search_below = 0.9, .search_only = true});
  EXPECT_EQ(r.moves, 0);
  EXPECT_EQ(t.mesh.nodes, start.nodes);
  r = guarded_smooth(
      t.mesh, &surface, t.fixed,
      {.sweeps = 10, .search_below = 0.9, .search_only = true, .surface_search = true});
  ASSERT_GT(r.min_scaled_jacobian_before, 0);
  EXPECT_GT(r.moves, 0);
  EXPECT_EQ(r.search_moves, r.moves);
  EXPECT_GT(r.min_scaled_jacobian_after, r.min_scaled_jacobian_before + 0.05);
  for (Index n = 0; n < t.mesh.num_nodes(); ++n) {
    if (t.fixed[n]) EXPECT_EQ(t.mesh.nodes[n], start.nodes[n]);
    if (t.mesh.node_on_surface[n]) EXPECT_NEAR(t.mesh.nodes[n].z(), 6.0, 1e-12);
  }
}

TEST(MeshGuardedSmoothing, SurfaceSearchLeavesNodesNextToAnInvalidHex) {
  TopOnPlane t = top_on_plane(0.3);
  const BlockGrid g{{6, 6, 6}};
  // Node (3, 3) on top pushed past (4, 3): the hexes around it fold.
  const Index folded = g.node(3, 3, 6);
  t.mesh.nodes[folded] = Vec3(4.4, 3.1, 6);
  const ClosestPointIndex index(t.plane);
  const SurfaceConstraint surface{t.plane, index};
  std::vector<std::uint8_t> next_to_invalid(t.mesh.nodes.size(), 0);
  for (const Hex& h : t.mesh.hexes) {
    HexCorners c;
    for (int k = 0; k < 8; ++k) c[k] = t.mesh.nodes[h[k]];
    if (min_jacobian_bound(c) <= 0)
      for (Index n : h) next_to_invalid[n] = 1;
  }
  ASSERT_EQ(next_to_invalid[folded], 1);
  const HexMesh start = t.mesh;
  const GuardedSmoothReport r = guarded_smooth(
      t.mesh, &surface, t.fixed,
      {.sweeps = 1, .search_below = 0.9, .search_only = true, .surface_search = true});
  EXPECT_GT(r.moves, 0);  // the nodes away from the fold do move
  for (Index n = 0; n < t.mesh.num_nodes(); ++n)
    if (next_to_invalid[n] && t.mesh.node_on_surface[n])
      EXPECT_EQ(t.mesh.nodes[n], start.nodes[n]) << "node " << n;
}

TEST(MeshGuardedSmoothing, SurfaceSearchKeepsNodesOnSharpEdges) {
  // The plane cut to the grid's top face: its rim is a boundary (sharp) edge,
  // and the top's rim nodes on it are free this time.
  TopOnPlane t = top_on_plane(0.3);
  t.plane.points = {Vec3(0, 0, 6), Vec3(6, 0, 6), Vec3(6, 6, 6), Vec3(0, 6, 6)};
  const BlockGrid g{{6, 6, 6}};
  std::vector<Index> rim;
  for (Index j = 0; j <= 6; ++j)
    for (Index i = 0; i <= 6; ++i)
      if (i == 0 || j == 0 || i == 6 || j == 6) {
        t.fixed[g.node(i, j, 6)] = 0;
        rim.push_back(g.node(i, j, 6));
      }
  const ClosestPointIndex index(t.plane);
  const SurfaceConstraint surface{t.plane, index};
  const HexMesh start = t.mesh;
  const GuardedSmoothReport r = guarded_smooth(
      t.mesh, &surface, t.fixed,
      {.sweeps = 10, .search_below = 0.9, .search_only = true, .surface_search = true});
  EXPECT_GT(r.moves, 0);
  // Each rim node stays on its side of the rim (it may slide along it), and
  // the four corners stay put.
  for (Index n : rim) {
    const Vec3 &x = t.mesh.nodes[n], &x0 = start.nodes[n];
    EXPECT_EQ(x.z(), 6.0);
    for (int a = 0; a < 2; ++a)
      if (x0[a] == 0 || x0[a] == 6) EXPECT_EQ(x[a], x0[a]) << "rim node " << n << " left the rim";
  }
  for (Index c : {g.node(0, 0, 6), g.node(6, 0, 6), g.node(6, 6, 6), g.node(0, 6, 6)})
    EXPECT_EQ(t.mesh.nodes[c], start.nodes[c]) << "corner " << c;
}

TEST(MeshGuardedSmoothing, NodesCrowdedOnASharpEdgeSpreadAlongIt) {
  // As above, with two rim nodes of the side y = 0 pushed together: the
  // Laplacian moves and the search slide them apart along the rim, and no
  // rim node leaves it.
  TopOnPlane t = top_on_plane(0.0);
  t.plane.points = {Vec3(0, 0, 6), Vec3(6, 0, 6), Vec3(6, 6, 6), Vec3(0, 6, 6)};
  const BlockGrid g{{6, 6, 6}};
  for (Index j = 0; j <= 6; ++j)
    for (Index i = 0; i <= 6; ++i)
      if (i == 0 || j == 0 || i == 6 || j == 6) t.fixed[g.node(i, j, 6)] = 0;
  const Index a = g.node(3, 0, 6), b = g.node(4, 0, 6);
  t.mesh.nodes[a].x() = 3.7;
  t.mesh.nodes[b].x() = 4.1;
  const ClosestPointIndex index(t.plane);
  const SurfaceConstraint surface{t.plane, index};
  const double gap = t.mesh.nodes[b].x() - t.mesh.nodes[a].x();
  const GuardedSmoothReport r =
      guarded_smooth(t.mesh, &surface, t.fixed, {.sweeps = 10, .search_below = 0.9});
  EXPECT_GT(r.min_scaled_jacobian_after, r.min_scaled_jacobian_before + 0.1);
  EXPECT_GT(t.mesh.nodes[b].x() - t.mesh.nodes[a].x(), gap + 0.3);
  for (Index i = 0; i <= 6; ++i) {
    EXPECT_EQ(t.mesh.nodes[g.node(i, 0, 6)].y(), 0.0) << "rim node " << i;
    EXPECT_EQ(t.mesh.nodes[g.node(i, 0, 6)].z(), 6.0) << "rim node " << i;
  }
}

TEST(MeshGuardedSmoothing, RaisesTheWorstElementOfABoneMeshOnItsSurface) {
  const auto path = kData / "surfaces" / "lunate.vtp";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  const LoadedSurface loaded = read_surface(path, {.scale = 1000.0});
  PhaseLog log;
  MeshSurfaceOptions options;
  options.block.alignment = BlockAlignment::principal;
  options.seeds.element_size = 1.5;
  MeshSurfaceResult r = mesh_surface(loaded.surface, options, log);
  const ClosestPointIndex index(loaded.surface);
  const SurfaceConstraint surface{loaded.surface, index};
  const GuardedSmoothReport g = guarded_smooth(r.mesh, &surface, {}, {.sweeps = 10});
  EXPECT_GE(g.min_scaled_jacobian_after, g.min_scaled_jacobian_before);
  EXPECT_GT(g.moves, 0);
  for (Index n = 0; n < r.mesh.num_nodes(); ++n) {
    if (r.mesh.node_on_surface[n]) {
      ASSERT_LT(index.closest(r.mesh.nodes[n]).distance_squared, 1e-18);
    }
  }
  std::cout << "lunate: min scaled Jacobian " << g.min_scaled_jacobian_before << " -> "
            << g.min_scaled_jacobian_after << ", " << g.moves << " moves\n";
}

}  // namespace
}  // namespace femesh

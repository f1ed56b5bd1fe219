// The elliptic (Winslow) interior: its fixed point on a straight box is the
// uniform grid, its stencils run across shared block faces, and on a curved
// domain it keeps every element valid.
#include "femesh/mesh/winslow_nodes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <set>

#include "femesh/core/error.hpp"
#include "femesh/mesh/block_grid.hpp"
#include "femesh/mesh/harmonic_nodes.hpp"
#include "femesh/mesh/node_adjacency.hpp"
#include "femesh/mesh/winslow_levels.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

struct Grid {
  BlockGrid g;
  std::vector<Vec3> x;
  std::vector<Hex> hexes;
  std::vector<Index> inner;
};

// The unit cube bent into a quarter of a thick ring (inner radius 1, outer 2):
// strongly curved, concave on the inside.
Vec3 bent_ring(const Vec3& p, bool) {
  const double r = 1 + p.x(), a = 0.5 * 3.14159265358979 * p.y();
  return Vec3(r * std::cos(a), r * std::sin(a), p.z());
}

// An n x n x n grid on the unit cube, interior nodes jittered; `map` bends it.
template <class Map>
Grid make_grid(int n, double jitter, Map&& map) {
  Grid G{BlockGrid{{n, n, n}}, {}, {}, {}};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-jitter, jitter);
  G.x.resize(G.g.num_nodes());
  for (Index k = 0; k < G.g.nk(); ++k)
    for (Index j = 0; j < G.g.nj(); ++j)
      for (Index i = 0; i < G.g.ni(); ++i) {
        Vec3 p(double(i) / n, double(j) / n, double(k) / n);
        const bool boundary = G.g.on_boundary(i, j, k);
        if (!boundary) {
          p += Vec3(d(rng), d(rng), d(rng)) / n;
          G.inner.push_back(G.g.node(i, j, k));
        }
        G.x[G.g.node(i, j, k)] = map(p, boundary);
      }
  G.hexes = test::structured_hex_grid(n, n, n).hexes;  // numbered as G.g numbers the nodes
  return G;
}

double min_bound(const Grid& G) {
  double m = 1e30;
  for (const Hex& h : G.hexes) {
    HexCorners c;
    for (int k = 0; k < 8; ++k) c[k] = G.x[h[k]];
    m = std::min(m, min_jacobian_bound(c));
  }
  return m;
}

TEST(MeshWinslow, UniformGridIsItsFixedPointAndEveryInteriorNodeIsRegular) {
  Grid G = make_grid(8, 0.3, [](const Vec3& p, bool) { return p; });
  const WinslowReport r =
      winslow_nodes(G.hexes, G.inner, {.max_iterations = 2000, .tolerance = 1e-12}, G.x);
  EXPECT_EQ(r.regular_nodes, 7 * 7 * 7);
  EXPECT_EQ(r.irregular_nodes, 0);
  EXPECT_LT(r.relative_residual, 1e-12);
  for (Index k = 0; k < G.g.nk(); ++k)
    for (Index j = 0; j < G.g.nj(); ++j)
      for (Index i = 0; i < G.g.ni(); ++i)
        EXPECT_LT((G.x[G.g.node(i, j, k)] - Vec3(i / 8.0, j / 8.0, k / 8.0)).norm(), 1e-8);
}

TEST(MeshWinslow, StencilsRunAcrossASharedBlockFace) {
  // Two 4^3 blocks side by side along x, numbered apart and joined by a
  // shared face: the face's inner nodes are regular too.
  Grid G = make_grid(4, 0.0, [](const Vec3& p, bool) { return p; });
  const Index n0 = G.g.num_nodes();
  std::vector<Index> second(n0);
  for (Index k = 0; k < G.g.nk(); ++k)
    for (Index j = 0; j < G.g.nj(); ++j)
      for (Index i = 0; i < G.g.ni(); ++i) {
        const Index local = G.g.node(i, j, k);
        if (i == 0) {
          second[local] = G.g.node(4, j, k);  // the shared face
        } else {
          second[local] = static_cast<Index>(G.x.size());
          G.x.push_back(G.x[local] + Vec3(1, 0, 0));
        }
      }
  const size_t first_hexes = G.hexes.size();
  for (size_t h = 0; h < first_hexes; ++h) {
    Hex hx = G.hexes[h];
    for (Index& v : hx) v = second[v];
    G.hexes.push_back(hx);
  }
  std::vector<Index> face_inner;
  for (Index k = 1; k < 4; ++k)
    for (Index j = 1; j < 4; ++j) face_inner.push_back(G.g.node(4, j, k));
  const WinslowReport r = winslow_nodes(G.hexes, face_inner, {.max_iterations = 5}, G.x);
  EXPECT_EQ(r.regular_nodes, 9);
  EXPECT_LT(r.relative_residual, 1e-12);  // the uniform grid does not move
}

TEST(MeshWinslow, KeepsAGridInABentDomainValid) {
  // The cube bent into a quarter of a thick ring (inner radius 1, outer 2):
  // strongly curved, concave on the inside.
  Grid G = make_grid(10, 0.0, bent_ring);
  // Start from a poor interior: the straight (transfinite-like) blend of
  // the boundary is replaced by the harmonic one, then Winslow.
  harmonic_nodes(hex_edge_adjacency(static_cast<Index>(G.x.size()), G.hexes), G.inner,
                 {.max_iterations = 500, .tolerance = 1e-10}, G.x);
  const double harmonic = min_bound(G);
  const WinslowReport r =
      winslow_nodes(G.hexes, G.inner, {.max_iterations = 500, .tolerance = 1e-8}, G.x);
  EXPECT_GT(min_bound(G), 0);
  EXPECT_LT(r.relative_residual, 1e-8);
  // Winslow's grid is better than the harmonic one here (the Laplacian
  // crowds nodes towards the concave inner wall), and close to the polar grid
  // (which is not its exact solution: Winslow spaces the radius like log r).
  EXPECT_GT(min_bound(G), 2 * harmonic);
  double worst = 0;
  for (Index k = 1; k < 10; ++k)
    for (Index j = 1; j < 10; ++j)
      for (Index i = 1; i < 10; ++i) {
        const Vec3 exact = bent_ring(Vec3(i / 10.0, j / 10.0, k / 10.0), false);
        worst = std::max(worst, (G.x[G.g.node(i, j, k)] - exact).norm());
      }
  std::cout << "ring: min Jacobian bound harmonic " << harmonic << ", Winslow " << min_bound(G)
            << ", distance from the polar grid " << worst << ", " << r.iterations
            << " iterations\n";
  EXPECT_LT(worst, 0.1);
}

TEST(MeshWinslow, OverRelaxationReachesTheSameGridInFewerSweeps) {
  // The bent ring of the test above at 16^3, from the harmonic interior:
  // plain Gauss-Seidel (relax 1) and over-relaxation (1.8) converge to the
  // same grid, the latter in a fraction of the sweeps.
  Grid plain = make_grid(16, 0.0, bent_ring);
  harmonic_nodes(hex_edge_adjacency(static_cast<Index>(plain.x.size()), plain.hexes), plain.inner,
                 {.max_iterations = 1000, .tolerance = 1e-10}, plain.x);
  Grid relaxed = plain;
  const WinslowReport a = winslow_nodes(
      plain.hexes, plain.inner, {.max_iterations = 5000, .tolerance = 1e-9, .relax = 1.0}, plain.x);
  const WinslowReport b =
      winslow_nodes(relaxed.hexes, relaxed.inner,
                    {.max_iterations = 5000, .tolerance = 1e-9, .relax = 1.8}, relaxed.x);
  EXPECT_EQ(b.irregular_nodes, 0);
  EXPECT_LT(a.relative_residual, 1e-9);
  EXPECT_LT(b.relative_residual, 1e-9);
  EXPECT_LT(3 * b.iterations, a.iterations);
  double apart = 0;
  for (Index n : plain.inner) apart = std::max(apart, (plain.x[n] - relaxed.x[n]).norm());
  EXPECT_LT(apart, 1e-5);
  EXPECT_GT(min_bound(relaxed), 0);
  std::cout << "ring 16^3: " << a.iterations << " sweeps at relax 1, " << b.iterations
            << " at 1.8; grids " << apart << " apart\n";
}

TEST(MeshWinslow, CoarserLevelsAreEveryOtherNodeOfEachBlock) {
  // Two 16 x 8 x 8 blocks sharing a face (the second's nodes numbered apart,
  // the face's shared): levels of 8 x 4 x 4 and 4 x 2 x 2 hexes per block
  // at min_divisions 2, only the first at 4, none at 16 (one axis has 8).
  const BlockGrid g{{16, 8, 8}};
  std::vector<Index> first(g.num_nodes()), second(g.num_nodes());
  Index next = 0;
  for (Index n = 0; n < g.num_nodes(); ++n) first[n] = next++;
  for (Index k = 0; k < g.nk(); ++k)
    for (Index j = 0; j < g.nj(); ++j)
      for (Index i = 0; i < g.ni(); ++i)
        second[g.node(i, j, k)] = i == 0 ? first[g.node(16, j, k)] : next++;
  const std::vector<StructuredBlockNodes> blocks = {{&g, false, &first}, {&g, false, &second}};
  const std::vector<WinslowLevel> levels = coarser_block_levels(blocks, next, 2);
  ASSERT_EQ(levels.size(), 2u);
  EXPECT_EQ(levels[0].hexes.size(), 2u * 8 * 4 * 4);
  EXPECT_EQ(levels[1].hexes.size(), 2u * 4 * 2 * 2);
  EXPECT_EQ(coarser_block_levels(blocks, next, 4).size(), 1u);
  EXPECT_TRUE(coarser_block_levels({{&g, false, &first}}, g.num_nodes(), 16).empty());
  for (size_t l = 0; l < levels.size(); ++l) {
    const WinslowLevel& L = levels[l];
    const Index stride = Index{2} << l;
    std::set<Index> on;
    for (const Hex& h : L.hexes) on.insert(h.begin(), h.end());
    // (9 x 5 x 5 nodes per block at stride 2, one face shared.)
    const Index per_axis[3] = {16 / stride + 1, 8 / stride + 1, 8 / stride + 1};
    EXPECT_EQ(static_cast<Index>(on.size()), (2 * per_axis[0] - 1) * per_axis[1] * per_axis[2]);
    // Each node of the level below appears once: on the level or as a child.
    const Index below[3] = {16 / (stride / 2) + 1, 8 / (stride / 2) + 1, 8 / (stride / 2) + 1};
    EXPECT_EQ(static_cast<Index>(on.size() + L.fine.size()),
              (2 * below[0] - 1) * below[1] * below[2]);
    for (size_t q = 0; q < L.fine.size(); ++q) {
      EXPECT_FALSE(on.count(L.fine[q]));
      const Index count = L.parent_offsets[q + 1] - L.parent_offsets[q];
      EXPECT_TRUE(count == 2 || count == 4 || count == 8);
      for (Index a = L.parent_offsets[q]; a < L.parent_offsets[q + 1]; ++a)
        EXPECT_TRUE(on.count(L.parents[a]));
    }
  }
}

TEST(MeshWinslow, NestedStartMeetsTheToleranceInFewerSweepsAndCloserToTheSolution) {
  // The bent ring at 32^3 from the harmonic interior, at the default
  // tolerance: sweeps on the grid alone, and sweeps after the coarser levels
  // (16^3, 8^3, 4^3). The nested start meets the tolerance in far fewer
  // sweeps on the fine grid, in less work in all (a coarse sweep costs about
  // 1/8 of the level below's), and ends closer to the converged grid.
  Grid plain = make_grid(32, 0.0, bent_ring);
  harmonic_nodes(hex_edge_adjacency(static_cast<Index>(plain.x.size()), plain.hexes), plain.inner,
                 {.max_iterations = 1000, .tolerance = 1e-10}, plain.x);
  Grid nested = plain, exact = plain;
  std::vector<Index> global(plain.g.num_nodes());
  for (Index n = 0; n < plain.g.num_nodes(); ++n) global[n] = n;
  const std::vector<WinslowLevel> levels =
      coarser_block_levels({{&plain.g, false, &global}}, plain.g.num_nodes(), 4);
  ASSERT_EQ(levels.size(), 3u);
  const WinslowReport converged = winslow_nodes(
      exact.hexes, exact.inner, {.max_iterations = 20000, .tolerance = 1e-9}, exact.x, levels);
  ASSERT_LT(converged.relative_residual, 1e-9);
  const WinslowOptions options{.max_iterations = 5000};  // the default tolerance
  const WinslowReport a = winslow_nodes(plain.hexes, plain.inner, options, plain.x);
  const WinslowReport b = winslow_nodes(nested.hexes, nested.inner, options, nested.x, levels);
  EXPECT_EQ(a.levels, 1);
  EXPECT_EQ(b.levels, 4);
  EXPECT_GT(b.coarse_sweeps, 0);
  EXPECT_LT(a.relative_residual, options.tolerance);
  EXPECT_LT(b.relative_residual, options.tolerance);
  EXPECT_LT(2 * b.iterations, a.iterations);
  EXPECT_LT(b.iterations + b.coarse_sweeps / 8.0, 0.6 * a.iterations);
  double off_plain = 0, off_nested = 0;
  for (Index n : plain.inner) {
    off_plain = std::max(off_plain, (plain.x[n] - exact.x[n]).norm());
    off_nested = std::max(off_nested, (nested.x[n] - exact.x[n]).norm());
  }
  EXPECT_LT(off_nested, off_plain);
  EXPECT_GT(min_bound(nested), 0);
  std::cout << "ring 32^3 to the default tolerance: " << a.iterations << " sweeps alone, "
            << off_plain << " from the solution; nested " << b.iterations << " fine + "
            << b.coarse_sweeps << " coarse, " << off_nested << " from it\n";
}

TEST(MeshWinslow, RejectsALevelWithMismatchedParents) {
  Grid G = make_grid(4, 0.0, [](const Vec3& p, bool) { return p; });
  WinslowLevel bad;
  bad.fine = {G.inner[0]};
  bad.parent_offsets = {0, 2};
  bad.parents = {0};
  EXPECT_THROW(winslow_nodes(G.hexes, G.inner, {}, G.x, {bad}), InputError);
}

}  // namespace
}  // namespace femesh

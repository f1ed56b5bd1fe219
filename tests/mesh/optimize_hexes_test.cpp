// Mesh optimization: the element energy's gradient, L-BFGS, and the optimizer's
// promises: folds undone, a valid mesh kept valid with its worst scaled
// Jacobian not lowered, surface nodes on the surface, fixed nodes bit for bit,
// the phalanx's last invalid hex repaired, and the same result at any thread count.
#include "femesh/mesh/optimize_hexes.hpp"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <random>

#include "femesh/core/error.hpp"
#include "femesh/mesh/block_grid.hpp"
#include "femesh/mesh/hex_barrier_energy.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/mesh/minimize_lbfgs.hpp"
#include "femesh/mesh/untangle_hexes.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"
#include "femesh/surface/closest_point_on_triangle.hpp"
#include "femesh/surface/read_surface.hpp"
#include "support/hex_validity.hpp"
#include "support/structured_hex_grid.hpp"
#include "support/uv_sphere.hpp"

namespace femesh {
namespace {

const std::filesystem::path kData = FEMESH_SHARED_DATA;

using test::uv_sphere;

// An n^3 grid of the cube [0, n]^3 (unit cells), boundary nodes marked on the surface.
HexMesh cube_grid(Index n) {
  const int c = static_cast<int>(n);
  return test::structured_hex_grid(c, c, c);
}

// Hexes not proven valid: a Bernstein coefficient of det J <= 0.
Index num_not_proven_valid(const HexMesh& m) { return test::num_not_proven_valid(m); }

double min_scaled_jacobian(const HexMesh& m) {
  return summarize_quality(compute_hex_quality(m.nodes, m.hexes))[HexMetric::scaled_jacobian].min;
}

// Largest distance from a surface node to the surface, by brute force over the triangles.
double max_surface_distance(const HexMesh& m, const TriangleSurface& s) {
  double worst = 0;
  for (Index n = 0; n < m.num_nodes(); ++n) {
    if (!m.node_on_surface[n]) continue;
    double best = std::numeric_limits<double>::infinity();
    for (const Tri& t : s.triangles) {
      const Vec3 c =
          closest_point_on_triangle(m.nodes[n], s.points[t[0]], s.points[t[1]], s.points[t[2]]);
      best = std::min(best, (c - m.nodes[n]).squaredNorm());
    }
    worst = std::max(worst, std::sqrt(best));
  }
  return worst;
}

HexCorners unit_cube(double h) {
  HexCorners x;
  for (int c = 0; c < 8; ++c) {
    const auto& uvw = hex::kCornerUvw[c];
    x[c] = h * Vec3(uvw[0], uvw[1], uvw[2]);
  }
  return x;
}

HexCorners distorted_cube(unsigned seed, double amount) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-amount, amount);
  HexCorners x = unit_cube(2.0);
  for (Vec3& p : x) p += Vec3(u(rng), u(rng), u(rng));
  return x;
}

TEST(HexBarrierEnergy, IsOnePlusTheVolumeWeightForAnIdealCube) {
  const HexBarrierValue v =
      hex_barrier_energy(unit_cube(3.0), 1.0 / 3.0, {.volume_weight = 0.5}, nullptr);
  EXPECT_NEAR(v.energy, 1.5, 1e-14);
  EXPECT_NEAR(v.min_coefficient, 1.0, 1e-14);
  EXPECT_NEAR(hex_validity(unit_cube(3.0), 1.0 / 3.0).min_scaled_jacobian, 1.0, 1e-14);
}

TEST(HexBarrierEnergy, MeasuresAreBernsteinAndVerdict) {
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const HexCorners x = distorted_cube(seed, 0.9);
    const HexBarrierValue v = hex_validity(x, 0.5);
    EXPECT_NEAR(v.min_coefficient * 8.0, min_jacobian_bound(x), 1e-12);
    const std::vector<Vec3> nodes(x.begin(), x.end());
    const HexQuality q = compute_hex_quality(nodes, {Hex{0, 1, 2, 3, 4, 5, 6, 7}});
    EXPECT_NEAR(v.min_scaled_jacobian, q[HexMetric::scaled_jacobian][0], 1e-12);
  }
}

// Checks the energy's gradient at x against central differences; false if
// the energy is infinite there (nothing to check). Sizes: one size or three.
template <class Sizes>
bool gradient_matches_differences(const HexCorners& x, const Sizes& sizes,
                                  const HexBarrierParams& p, unsigned seed) {
  HexGradient g;
  const HexBarrierValue v = hex_barrier_energy(x, sizes, p, &g);
  if (!std::isfinite(v.energy)) return false;
  const double h = 1e-6;
  for (int c = 0; c < 8; ++c)
    for (int d = 0; d < 3; ++d) {
      HexCorners plus = x, minus = x;
      plus[c][d] += h;
      minus[c][d] -= h;
      const double fd = (hex_barrier_energy(plus, sizes, p, nullptr).energy -
                         hex_barrier_energy(minus, sizes, p, nullptr).energy) /
                        (2 * h);
      EXPECT_NEAR(g[c][d], fd, 1e-6 * std::max(1.0, std::abs(fd)))
          << "seed " << seed << " corner " << c << " axis " << d;
    }
  return true;
}

TEST(HexBarrierEnergy, GradientMatchesFiniteDifferences) {
  // Valid hexes with the pure barrier, and folded ones with eps > 0 (a valid
  // draw that is invalid has nothing to check).
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const bool folded = seed > 6;
    const HexCorners x = distorted_cube(seed, folded ? 1.6 : 0.5);
    const HexBarrierParams p{.eps = folded ? 0.3 : 0.0, .volume_weight = 0.7};
    gradient_matches_differences(x, 0.45, p, seed);
  }
}

TEST(HexBarrierEnergy, IsInfiniteForAnInvalidHexWithoutRegularisation) {
  HexCorners x = unit_cube(1.0);
  x[6] = Vec3(0.1, 0.1, 0.1);  // through the opposite corner
  EXPECT_FALSE(std::isfinite(hex_barrier_energy(x, 1.0, {.eps = 0.0}, nullptr).energy));
  EXPECT_TRUE(std::isfinite(hex_barrier_energy(x, 1.0, {.eps = 0.1}, nullptr).energy));
}

// A box of edges (a, b, c) along u, v, w, turned by a rotation that mixes all axes.
HexCorners rotated_box(double a, double b, double c) {
  const Eigen::Matrix3d turn =
      (Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized()) * Eigen::AngleAxisd(-1.1, Vec3::UnitX()))
          .toRotationMatrix();
  HexCorners x;
  for (int k = 0; k < 8; ++k) {
    const auto& uvw = hex::kCornerUvw[k];
    x[k] = turn * Vec3(a * uvw[0], b * uvw[1], c * uvw[2]) + Vec3(0.3, -2.0, 5.0);
  }
  return x;
}

TEST(HexBarrierEnergy, AnElongatedBoxIsIdealAgainstItsOwnSizesAndNotAgainstACube) {
  const HexCorners x = rotated_box(7.0, 1.0, 1.0);
  const HexBarrierParams p{.volume_weight = 0.5};
  HexGradient g;
  const HexBarrierValue v = hex_barrier_energy(x, HexInverseSizes{1.0 / 7.0, 1.0, 1.0}, p, &g);
  EXPECT_NEAR(v.energy, 1.5, 1e-12);
  EXPECT_NEAR(v.min_coefficient, 1.0, 1e-12);
  for (const Vec3& gc : g) EXPECT_LT(gc.norm(), 1e-12);  // a minimum
  // Against the cube of its mean edge (3), what one size per hex measured:
  // shape |diag(7, 1, 1) / 3|_F^2 / (3 (7 / 27)^(2/3)) = 51 / (27 (7/27)^(2/3)).
  const HexBarrierValue cube = hex_barrier_energy(x, 1.0 / hex_mean_edge(x), p, nullptr);
  const double shape = 51.0 / 27.0 / std::pow(7.0 / 27.0, 2.0 / 3.0);
  const double volume = (std::pow(7.0 / 27.0, 2) + 1) / (2 * 7.0 / 27.0);
  EXPECT_NEAR(cube.energy, shape + 0.5 * volume, 1e-12);
  EXPECT_GT(cube.energy, 5.0);
}

TEST(HexBarrierEnergy, TargetSizesAreBoxesOnlyWhereAnAxisIsElongated) {
  const HexCorners x = rotated_box(7.0, 1.0, 1.0);
  const std::array<double, 3> h = hex_axis_mean_edges(x);
  EXPECT_NEAR(h[0], 7.0, 1e-13);
  EXPECT_NEAR(h[1], 1.0, 1e-13);
  EXPECT_NEAR(h[2], 1.0, 1e-13);
  const HexInverseSizes free = hex_target_inverse_sizes(x, 8.0);
  EXPECT_NEAR(free[0], 1.0 / 7.0, 1e-13);
  EXPECT_NEAR(free[1], 1.0, 1e-13);
  EXPECT_NEAR(free[2], 1.0, 1e-13);
  const HexInverseSizes limited = hex_target_inverse_sizes(x, 4.0);  // at most 4 x the middle
  EXPECT_NEAR(limited[0], 1.0 / 4.0, 1e-13);
  EXPECT_NEAR(limited[1], 1.0, 1e-13);
  // A limit of 1: the cube of the mean edge, bit for bit the one size of before.
  const double cube = 1.0 / hex_mean_edge(x);
  for (double s : hex_target_inverse_sizes(x, 1.0)) EXPECT_EQ(s, cube);
  // Never thinner than wide: an elongated layer hex 7 x 1 x 0.2 aims at 7 x 1 x 1.
  const HexInverseSizes layer = hex_target_inverse_sizes(rotated_box(1.0, 0.2, 7.0), 8.0);
  EXPECT_NEAR(layer[0], 1.0, 1e-13);
  EXPECT_NEAR(layer[1], 1.0, 1e-13);
  EXPECT_NEAR(layer[2], 1.0 / 7.0, 1e-13);
  // Not elongated (crushed, thin, or near a cube): the cube of the mean edge.
  for (const HexCorners& y : {rotated_box(1.0, 1.0, 1e-3), rotated_box(1.0, 0.2, 1.0),
                              rotated_box(1.0, 1.9, 1.0), rotated_box(5.0, 5.0, 1.0)}) {
    const double m = 1.0 / hex_mean_edge(y);
    for (double s : hex_target_inverse_sizes(y, 8.0)) EXPECT_EQ(s, m);
  }
  EXPECT_EQ(hex_target_inverse_sizes(rotated_box(0.0, 0.0, 0.0), 8.0)[0], 0.0);
}

TEST(HexBarrierEnergy, SizesScaleTheCoefficientsButNotValidityOrTheScaledJacobian) {
  const HexInverseSizes sizes{1.0 / 7.0, 2.0, 0.5};
  for (unsigned seed = 1; seed <= 20; ++seed) {
    const HexCorners x = distorted_cube(seed, 1.2);
    const HexBarrierValue one = hex_validity(x, 1.0), three = hex_validity(x, sizes);
    EXPECT_NEAR(three.min_coefficient, one.min_coefficient / 7.0, 1e-12);
    EXPECT_EQ(three.min_coefficient > 0, one.min_coefficient > 0);
    EXPECT_NEAR(three.min_scaled_jacobian, one.min_scaled_jacobian, 1e-12);
  }
}

TEST(HexBarrierEnergy, GradientMatchesFiniteDifferencesWithAnisotropicSizes) {
  // Boxes 7:1:1 distorted (valid, pure barrier) and folded (eps > 0).
  const HexInverseSizes sizes{1.0 / 14.0, 0.5, 0.45};
  int checked = 0;
  for (unsigned seed = 1; seed <= 12; ++seed) {
    const bool folded = seed > 6;
    HexCorners x = distorted_cube(seed, folded ? 1.6 : 0.5);
    for (Vec3& c : x) c.x() *= 7.0;
    const HexBarrierParams p{.eps = folded ? 0.3 : 0.0, .volume_weight = 0.7};
    checked += gradient_matches_differences(x, sizes, p, seed) ? 1 : 0;
  }
  EXPECT_GE(checked, 8);
}

// Rosenbrock's function in n dimensions, unconstrained.
class Rosenbrock final : public LbfgsProblem {
 public:
  double evaluate(std::span<const double> x, std::span<double> g) override {
    double f = 0;
    for (double& v : g) v = 0;
    for (size_t i = 0; i + 1 < x.size(); ++i) {
      const double a = x[i + 1] - x[i] * x[i], b = 1 - x[i];
      f += 100 * a * a + b * b;
      g[i] += -400 * a * x[i] - 2 * b;
      g[i + 1] += 200 * a;
    }
    return f;
  }
  void step(std::span<const double> x, std::span<const double> d, double t,
            std::span<double> out) override {
    for (size_t i = 0; i < x.size(); ++i) out[i] = x[i] + t * d[i];
  }
  // A trust radius of 0.5 in every coordinate.
  void limit(std::span<double> d) override {
    double largest = 0;
    for (double v : d) largest = std::max(largest, std::abs(v));
    if (largest > 0.5)
      for (double& v : d) v *= 0.5 / largest;
  }
};

TEST(MinimizeLbfgs, FindsTheMinimumOfRosenbrock) {
  Rosenbrock f;
  std::vector<double> x(10, -1.2);
  const LbfgsReport r = minimize_lbfgs(f, x, {.max_iterations = 500, .relative_tolerance = 0.0});
  EXPECT_LT(r.energy_after, 1e-10);
  for (double v : x) EXPECT_NEAR(v, 1.0, 1e-4);
}

// Four interior nodes of an 8^3 grid pushed by `by` (past their neighbours
// where a move exceeds a cell): folds all around each.
void fold_four_nodes(HexMesh& m, const std::array<Vec3, 4>& by) {
  const BlockGrid g{{8, 8, 8}};
  m.nodes[g.node(2, 2, 2)] += by[0];
  m.nodes[g.node(4, 4, 4)] += by[1];
  m.nodes[g.node(6, 2, 5)] += by[2];
  m.nodes[g.node(5, 6, 3)] += by[3];
}

// The grid's boundary nodes as fixed flags; they no longer slide.
std::vector<std::uint8_t> fix_boundary(HexMesh& m) {
  std::vector<std::uint8_t> fixed(m.node_on_surface.begin(), m.node_on_surface.end());
  m.node_on_surface.clear();
  return fixed;
}

TEST(OptimizeHexes, UntanglesAFoldedGridWithItsBoundaryFixedBitForBit) {
  HexMesh m = cube_grid(8);
  // Interior nodes pushed past their neighbours (unit cells).
  fold_four_nodes(
      m, {Vec3(1.4, 1.2, 0.9), Vec3(-1.2, -1.1, -1.3), Vec3(-1.3, 1.5, 0.0), Vec3(0.0, -1.6, 1.2)});
  const HexMesh before = m;
  const Index folded = num_not_proven_valid(m);
  ASSERT_GT(folded, 8);
  const std::vector<std::uint8_t> fixed = fix_boundary(m);
  const OptimizeReport r = optimize_hexes(m, nullptr, fixed);
  EXPECT_EQ(r.invalid_before, folded);
  EXPECT_EQ(r.invalid_after, 0);
  EXPECT_EQ(num_not_proven_valid(m), 0);
  EXPECT_GT(r.untangle_passes, 0);
  for (Index n = 0; n < m.num_nodes(); ++n)
    if (fixed[n]) ASSERT_EQ(m.nodes[n], before.nodes[n]) << "node " << n;
  EXPECT_NEAR(r.min_scaled_jacobian_after, min_scaled_jacobian(m), 1e-12);
}

TEST(OptimizeHexes, UntanglesWhatTheNodeWiseUntanglerCannotReach) {
  // A whole layer of interior nodes pushed through the next one: every hex
  // between them is inverted, and no single node can undo it.
  HexMesh m = cube_grid(6);
  const BlockGrid g{{6, 6, 6}};
  for (Index j = 1; j < 6; ++j)
    for (Index i = 1; i < 6; ++i) m.nodes[g.node(i, j, 3)].z() = 4.6;
  ASSERT_GT(num_not_proven_valid(m), 20);
  HexMesh local = m;
  EXPECT_GT(untangle_hexes(local, nullptr).num_inverted_after, 0);  // boundary fixed there too
  const std::vector<std::uint8_t> fixed = fix_boundary(m);
  const OptimizeReport r = optimize_hexes(m, nullptr, fixed);
  EXPECT_EQ(r.invalid_after, 0);
  EXPECT_EQ(num_not_proven_valid(m), 0);
}

// The cube grid stretched 7 times along x: cells 7:1:1, as --divisions makes
// them along a long bone.
HexMesh elongated_grid(Index n) {
  HexMesh m = cube_grid(n);
  for (Vec3& p : m.nodes) p.x() *= 7.0;
  return m;
}

TEST(OptimizeHexes, UntanglesFoldedElongatedCellsAndKeepsTheirShape) {
  // Folds along the long axis and across it; boundary fixed.
  HexMesh m = elongated_grid(8);
  fold_four_nodes(
      m, {Vec3(9.0, 1.2, 0.9), Vec3(-1.0, -1.3, -1.3), Vec3(-8.0, 1.5, 0.0), Vec3(0.0, -1.6, 1.2)});
  const Index folded = num_not_proven_valid(m);
  ASSERT_GT(folded, 8);
  const std::vector<std::uint8_t> fixed = fix_boundary(m);
  double worst[2] = {0, 0};  // min SJ: [0] against boxes, [1] against cubes
  for (int cubes = 0; cubes < 2; ++cubes) {
    HexMesh run = m;
    OptimizeOptions options;
    options.target_anisotropy = cubes ? 1.0 : 8.0;
    const OptimizeReport r = optimize_hexes(run, nullptr, fixed, options);
    EXPECT_EQ(r.invalid_before, folded);
    EXPECT_EQ(r.invalid_after, 0) << "cubes " << cubes;
    EXPECT_EQ(num_not_proven_valid(run), 0) << "cubes " << cubes;
    worst[cubes] = min_scaled_jacobian(run);
    EXPECT_NEAR(r.min_scaled_jacobian_after, worst[cubes], 1e-12);
  }
  // Against their own boxes (the folded ones against cubes: their shape is
  // the fold's) the cells relax back towards 7:1:1, and the worst is better
  // than the compromise with cubes (0.68 against 0.53 on 2026-12-22).
  EXPECT_GT(worst[0], 0.6);
  EXPECT_GT(worst[0], worst[1] + 0.05);
}

TEST(OptimizeHexes, MeasuresAMeshOfNearCubesAgainstCubesBitForBit) {
  // Near-cubes with a few hexes stretched (a defect, not the grid's intent):
  // the default targets are the cubes of before, so the result is the same
  // bit for bit as with target_anisotropy 1.
  HexMesh m = cube_grid(6);
  const BlockGrid g{{6, 6, 6}};
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (Index n = 0; n < m.num_nodes(); ++n)
    if (!m.node_on_surface[n]) m.nodes[n] += Vec3(u(rng), u(rng), u(rng));
  m.nodes[g.node(3, 3, 3)] += Vec3(0.0, 0.0, 0.8);  // 2.3 : 1 : 1 and a crushed neighbour
  m.nodes[g.node(3, 3, 4)] += Vec3(0.0, 0.0, 1.6);
  const HexMesh original = m;
  HexMesh cubes = m;
  OptimizeOptions cube_options;
  cube_options.target_anisotropy = 1.0;
  const OptimizeReport r = optimize_hexes(m, nullptr, {});
  const OptimizeReport c = optimize_hexes(cubes, nullptr, {}, cube_options);
  EXPECT_GT(r.iterations, 0);
  EXPECT_EQ(r.hex_evaluations, c.hex_evaluations);
  for (Index n = 0; n < m.num_nodes(); ++n) ASSERT_EQ(m.nodes[n], cubes.nodes[n]) << "node " << n;
  // Stretched along z as a whole, the same mesh is a grid of elongated cells:
  // then the targets are boxes, and the result differs.
  HexMesh boxes = original;
  for (Vec3& p : boxes.nodes) p.z() *= 5.0;
  cubes = boxes;
  const OptimizeReport b = optimize_hexes(boxes, nullptr, {});
  optimize_hexes(cubes, nullptr, {}, cube_options);
  EXPECT_GT(b.iterations, 0);
  EXPECT_EQ(b.invalid_after, 0);
  EXPECT_NE(boxes.nodes, cubes.nodes);
}

TEST(OptimizeHexes, KeepsAValidMeshValidAndDoesNotLowerItsWorstScaledJacobian) {
  HexMesh m = cube_grid(6);
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  for (Index n = 0; n < m.num_nodes(); ++n)
    if (!m.node_on_surface[n]) m.nodes[n] += Vec3(u(rng), u(rng), u(rng));
  ASSERT_EQ(num_not_proven_valid(m), 0);
  const double sj_before = min_scaled_jacobian(m);
  const HexMesh before = m;
  const OptimizeReport r = optimize_hexes(m, nullptr, {});  // boundary: on the surface, no surface
  EXPECT_EQ(r.invalid_before, 0);
  EXPECT_EQ(r.invalid_after, 0);
  EXPECT_EQ(r.untangle_passes, 0);
  EXPECT_EQ(num_not_proven_valid(m), 0);
  const double sj_after = min_scaled_jacobian(m);
  EXPECT_GE(sj_after, sj_before - 1e-12);
  EXPECT_GT(sj_after, sj_before + 0.05);  // and it does improve the worst
  EXPECT_NEAR(r.min_scaled_jacobian_before, sj_before, 1e-12);
  EXPECT_NEAR(r.min_scaled_jacobian_after, sj_after, 1e-12);
  EXPECT_GT(r.mean_scaled_jacobian_after, r.mean_scaled_jacobian_before);
  for (Index n = 0; n < m.num_nodes(); ++n)
    if (m.node_on_surface[n]) ASSERT_EQ(m.nodes[n], before.nodes[n]);
}

// An n^3 block grid around the origin whose boundary is projected onto a
// sphere of radius 10, the interior a shrunken copy of the cube grid, its
// middle node folded; the block's 8 corners fixed.
struct SphereCase {
  TriangleSurface surface = uv_sphere(10, 48);
  ClosestPointIndex index{surface};
  HexMesh mesh;
  std::vector<std::uint8_t> fixed;

  explicit SphereCase(Index n = 6) {
    const BlockGrid g{{n, n, n}};
    mesh = cube_grid(n);
    fixed.assign(mesh.nodes.size(), 0);
    for (Index k = 0; k <= n; ++k)
      for (Index j = 0; j <= n; ++j)
        for (Index i = 0; i <= n; ++i) {
          const Index at = g.node(i, j, k);
          const Vec3 c = (Vec3(i, j, k) - Vec3::Constant(n / 2.0)) * (2.0 / n);  // in [-1, 1]^3
          mesh.nodes[at] = g.on_boundary(i, j, k) ? index.closest(20.0 * c).point : Vec3(5.0 * c);
          const bool corner = (i == 0 || i == n) && (j == 0 || j == n) && (k == 0 || k == n);
          fixed[at] = corner ? 1 : 0;
        }
    mesh.nodes[g.node(n / 2, n / 2, n / 2)] += Vec3(2.4, 2.0, 1.5) * (6.0 / n);
  }
};

TEST(OptimizeHexes, SlidesSurfaceNodesOnTheSurfaceAndKeepsFixedNodes) {
  SphereCase c;
  const SurfaceConstraint surface{c.surface, c.index};
  const HexMesh before = c.mesh;
  ASSERT_GT(num_not_proven_valid(c.mesh), 0);
  const double sj_before = min_scaled_jacobian(c.mesh);
  const OptimizeReport r = optimize_hexes(c.mesh, &surface, c.fixed);
  EXPECT_EQ(r.invalid_after, 0);
  EXPECT_EQ(num_not_proven_valid(c.mesh), 0);
  EXPECT_GT(min_scaled_jacobian(c.mesh), sj_before);
  EXPECT_LE(max_surface_distance(c.mesh, c.surface), 1e-9 * 20.0);
  Index moved_on_surface = 0;
  for (Index n = 0; n < c.mesh.num_nodes(); ++n) {
    if (c.fixed[n]) ASSERT_EQ(c.mesh.nodes[n], before.nodes[n]) << "node " << n;
    if (c.mesh.node_on_surface[n] && c.mesh.nodes[n] != before.nodes[n]) ++moved_on_surface;
  }
  EXPECT_GT(moved_on_surface, 0);  // they did slide
}

TEST(OptimizeHexes, IsBitForBitTheSameAtAnyThreadCount) {
  // Regions (the defaults) and the whole mesh at once; 14^3 hexes make
  // several chunks of hexes, nodes and coordinates.
  for (const OptimizeOptions& options :
       {OptimizeOptions{}, OptimizeOptions{.untangle_rings = -1, .improve_rings = -1}}) {
    auto run = [&](int threads) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      SphereCase c(14);
      const SurfaceConstraint surface{c.surface, c.index};
      const OptimizeReport r = optimize_hexes(c.mesh, &surface, c.fixed, options);
      EXPECT_GT(r.iterations, 0);
      return c.mesh.nodes;
    };
    const std::vector<Vec3> one = run(1), two = run(2);
    ASSERT_EQ(one.size(), two.size());
    for (size_t n = 0; n < one.size(); ++n) ASSERT_EQ(one[n], two[n]) << "node " << n;
  }
}

// Per hex: its faces whose four corners are all marked on the surface.
std::vector<int> faces_on_surface(const HexMesh& m) {
  std::vector<int> count(m.hexes.size(), 0);
  for (size_t h = 0; h < m.hexes.size(); ++h)
    for (const auto& face : hex::kFaces) {
      bool on = true;
      for (int c : face) on = on && m.node_on_surface[m.hexes[h][c]] != 0;
      count[h] += on ? 1 : 0;
    }
  return count;
}

// Before a boundary layer (post_mesh_stages), hexes with two faces on the
// surface are left to the layer: on a valid mesh they do not seed the
// improvement, the others still do, and the promises hold.
TEST(OptimizeHexes, LeavesHexesWithSeveralSurfaceFacesOutOfTheSeedsOfAValidMesh) {
  HexMesh m = cube_grid(8);
  const BlockGrid g{{8, 8, 8}};
  // An interior node next to a grid edge pulled toward it (the hexes on the
  // edge, with two faces on the boundary, flatten) and one in the middle
  // pushed (hexes with no face there).
  m.nodes[g.node(4, 1, 1)] += Vec3(0, -0.45, -0.45);
  m.nodes[g.node(4, 4, 4)] += Vec3(0.35, 0.3, 0.32);
  ASSERT_EQ(num_not_proven_valid(m), 0);
  const std::vector<int> faces = faces_on_surface(m);
  const std::vector<double> sj = compute_hex_quality(m.nodes, m.hexes)[HexMetric::scaled_jacobian];
  const double below = 0.3;
  Index flat_seeds = 0, other_seeds = 0;
  for (size_t h = 0; h < sj.size(); ++h)
    if (sj[h] < below) (faces[h] >= 2 ? flat_seeds : other_seeds) += 1;
  ASSERT_GT(flat_seeds, 0);
  ASSERT_GT(other_seeds, 0);
  // The hexes a pass evaluates: those with a movable (here: interior) corner
  // of a seed, with or without the flat seeds.
  auto energy_hexes = [&](bool with_flat) {
    std::vector<std::uint8_t> var(m.nodes.size(), 0);
    for (size_t h = 0; h < sj.size(); ++h)
      if (sj[h] < below && (with_flat || faces[h] < 2))
        for (Index n : m.hexes[h]) var[n] = m.node_on_surface[n] ? 0 : 1;
    Index count = 0;
    for (const Hex& hex : m.hexes)
      count += std::any_of(hex.begin(), hex.end(), [&](Index n) { return var[n] != 0; });
    return count;
  };
  ASSERT_LT(energy_hexes(false), energy_hexes(true));
  // Rings 0: the first pass's region is its seeds.
  const OptimizeOptions all{.improve_passes = 1, .improve_below = below, .improve_rings = 0};
  OptimizeOptions layered = all;
  layered.improve_max_surface_faces = 1;
  HexMesh a = m, b = m;
  const OptimizeReport ra = optimize_hexes(a, nullptr, {}, all);
  const OptimizeReport rb = optimize_hexes(b, nullptr, {}, layered);
  EXPECT_EQ(ra.max_region_hexes, energy_hexes(true));
  EXPECT_EQ(rb.max_region_hexes, energy_hexes(false));
  EXPECT_LT(rb.hex_evaluations, ra.hex_evaluations);
  EXPECT_EQ(num_not_proven_valid(b), 0);
  EXPECT_GE(min_scaled_jacobian(b), min_scaled_jacobian(m) - 1e-12);
  EXPECT_GT(rb.mean_scaled_jacobian_after, rb.mean_scaled_jacobian_before);
  // The pulled node is a corner of no seed left: it stays.
  bool other_seed_at_it = false;
  for (size_t h = 0; h < sj.size(); ++h)
    if (sj[h] < below && faces[h] < 2)
      for (Index n : m.hexes[h]) other_seed_at_it = other_seed_at_it || n == g.node(4, 1, 1);
  ASSERT_FALSE(other_seed_at_it);
  EXPECT_EQ(b.nodes[g.node(4, 1, 1)], m.nodes[g.node(4, 1, 1)]);
  EXPECT_NE(b.nodes[g.node(4, 4, 4)], m.nodes[g.node(4, 4, 4)]);
}

// With a hex invalid when the improvement starts, every hex seeds: the same
// result bit for bit.
TEST(OptimizeHexes, LetsEveryHexSeedWhenAHexIsInvalid) {
  HexMesh m = cube_grid(8);
  const BlockGrid g{{8, 8, 8}};
  m.nodes[g.node(4, 1, 1)] += Vec3(0, -0.45, -0.45);
  m.nodes[g.node(4, 4, 4)] += Vec3(1.6, 1.5, 1.4);  // folds its hexes
  ASSERT_GT(num_not_proven_valid(m), 0);
  // A valid hex with two faces on the boundary below improve_below (0.3).
  const std::vector<int> faces = faces_on_surface(m);
  const std::vector<double> sj = compute_hex_quality(m.nodes, m.hexes)[HexMetric::scaled_jacobian];
  bool flat_seed = false;
  for (size_t h = 0; h < sj.size(); ++h) {
    HexCorners x;
    for (int k = 0; k < 8; ++k) x[k] = m.nodes[m.hexes[h][k]];
    flat_seed = flat_seed || (faces[h] >= 2 && sj[h] < 0.3 && min_jacobian_bound(x) > 0);
  }
  ASSERT_TRUE(flat_seed);
  const OptimizeOptions all{.max_passes = 0, .improve_rings = 0};  // left invalid
  OptimizeOptions layered = all;
  layered.improve_max_surface_faces = 1;
  HexMesh a = m, b = m;
  const OptimizeReport ra = optimize_hexes(a, nullptr, {}, all);
  const OptimizeReport rb = optimize_hexes(b, nullptr, {}, layered);
  EXPECT_GT(ra.improve_passes, 0);
  EXPECT_EQ(ra.max_region_hexes, rb.max_region_hexes);
  for (Index n = 0; n < m.num_nodes(); ++n) ASSERT_EQ(a.nodes[n], b.nodes[n]) << "node " << n;
}

TEST(OptimizeHexes, RejectsFlagsOfTheWrongSize) {
  HexMesh m = cube_grid(2);
  EXPECT_THROW(optimize_hexes(m, nullptr, std::vector<std::uint8_t>(3, 0)), InputError);
  m.hexes[0][3] = 1000;
  EXPECT_THROW(optimize_hexes(m, nullptr, {}), InputError);
}

TEST(OptimizeHexes, RepairsThePhalanxThatNodeWiseUntanglingLeavesInvalid) {
  const auto path = kData / "surfaces" / "phalanx_index_proximal.vtp";
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared data absent: " << path;
  const LoadedSurface loaded = read_surface(path, {.scale = 1000.0});
  PhaseLog log;
  MeshSurfaceOptions options;
  options.meshing.optimize = false;        // the pipeline's own call is what this test checks
  options.meshing.boundary_layer = false;  // the blocks' own hexes, as the node-wise pass left them
  // The axis-aligned box and the harmonic interior, where that pass leaves
  // folds (the default tighter box and elliptic interior leave none).
  options.block.alignment = BlockAlignment::axes;
  options.meshing.mesh.interior_method = InteriorMethod::harmonic;
  MeshSurfaceResult r = mesh_surface(loaded.surface, options, log);
  ASSERT_GT(r.untangle.num_inverted_after, 0) << "the node-wise pass no longer leaves a fold here";
  const ClosestPointIndex index(loaded.surface);
  const SurfaceConstraint surface{loaded.surface, index};
  const OptimizeReport o = optimize_hexes(r.mesh, &surface, {});
  EXPECT_EQ(o.invalid_before, r.untangle.num_inverted_after);
  EXPECT_EQ(o.invalid_after, 0);
  EXPECT_EQ(num_not_proven_valid(r.mesh), 0);
  const QualitySummary after = summarize_quality(compute_hex_quality(r.mesh.nodes, r.mesh.hexes));
  EXPECT_EQ(after.num_nonpositive_jacobian, 0);
  EXPECT_GT(after[HexMetric::scaled_jacobian].min, r.summary[HexMetric::scaled_jacobian].min);
  EXPECT_GT(after[HexMetric::scaled_jacobian].min, 0.0);
  const double diag = loaded.surface.bounds().diagonal();
  for (Index n = 0; n < r.mesh.num_nodes(); ++n)
    if (r.mesh.node_on_surface[n])
      ASSERT_LE(std::sqrt(index.closest(r.mesh.nodes[n]).distance_squared), 1e-9 * diag);
  std::cout << "phalanx: invalid " << o.invalid_before << " -> " << o.invalid_after << ", min SJ "
            << o.min_scaled_jacobian_before << " -> " << o.min_scaled_jacobian_after << ", mean "
            << o.mean_scaled_jacobian_before << " -> " << o.mean_scaled_jacobian_after << ", "
            << o.iterations << " iterations, " << o.seconds << " s\n";
}

}  // namespace
}  // namespace femesh

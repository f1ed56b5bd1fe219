// Tests of quadratic_hexes: the 20-node Jacobian against an affine map, mid-edge
// nodes of a ball's boundary on its sphere with every element valid, and
// projections that would fold an element pulled back.
#include "femesh/mesh/quadratic_hexes.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

std::array<Vec3, 20> element(const HexMesh& m, const QuadraticHexes& q, size_t h) {
  std::array<Vec3, 20> x;
  for (int a = 0; a < 8; ++a) x[a] = m.nodes[m.hexes[h][a]];
  for (int e = 0; e < 12; ++e) x[8 + e] = q.edge_nodes[q.hex_edges[h][e]];
  return x;
}

TEST(QuadraticHexes, JacobianOfAnAffineElementIsConstant) {
  Mat3 a;
  a << 2, 0.3, 0, 0.1, 1, 0.2, 0, -0.4, 3;
  const HexMesh cube = test::structured_hex_grid(1, 1, 1);
  const QuadraticHexes q = quadratic_hexes(cube, nullptr);
  std::array<Vec3, 20> x = element(cube, q, 0);
  for (Vec3& p : x) p = a * p + Vec3(1, 2, 3);
  // Natural coordinates span 2 per unit length: det J = det(a) / 8.
  EXPECT_NEAR(min_quadratic_hex_jacobian(x), a.determinant() / 8, 1e-12);
  std::swap(x[0], x[1]);
  EXPECT_LT(min_quadratic_hex_jacobian(x), 0);
}

// A UV sphere of radius 1.
TriangleSurface sphere(int nu, int nv) {
  TriangleSurface s;
  s.points.push_back(Vec3(0, 0, -1));
  for (int j = 1; j < nv; ++j) {
    const double t = M_PI * j / nv - M_PI / 2;
    for (int i = 0; i < nu; ++i) {
      const double p = 2 * M_PI * i / nu;
      s.points.push_back(Vec3(std::cos(t) * std::cos(p), std::cos(t) * std::sin(p), std::sin(t)));
    }
  }
  s.points.push_back(Vec3(0, 0, 1));
  auto ring = [nu](int j, int i) { return static_cast<Index>(1 + (j - 1) * nu + (i % nu)); };
  const Index top = static_cast<Index>(s.points.size() - 1);
  for (int i = 0; i < nu; ++i) {
    s.triangles.push_back({0, ring(1, i + 1), ring(1, i)});
    s.triangles.push_back({top, ring(nv - 1, i), ring(nv - 1, i + 1)});
    for (int j = 1; j + 1 < nv; ++j) {
      s.triangles.push_back({ring(j, i), ring(j, i + 1), ring(j + 1, i + 1)});
      s.triangles.push_back({ring(j, i), ring(j + 1, i + 1), ring(j + 1, i)});
    }
  }
  return s;
}

TEST(QuadraticHexes, BallBoundaryMidEdgesLieOnTheSphere) {
  const int n = 4;
  HexMesh ball =
      test::structured_hex_grid(n, n, n, {.cell_size = 2.0 / n, .origin = Vec3(-1, -1, -1)});
  for (Vec3& x : ball.nodes) {  // the cube onto the ball, its boundary onto the sphere
    if (x.norm() > 0) x *= x.lpNorm<Eigen::Infinity>() / x.norm();
  }
  const TriangleSurface s = sphere(96, 48);
  const ClosestPointIndex index(s);
  const SurfaceConstraint constraint{s, index};
  const QuadraticHexes straight = quadratic_hexes(ball, nullptr);
  const QuadraticHexes curved = quadratic_hexes(ball, &constraint);
  EXPECT_EQ(straight.edge_nodes.size(), static_cast<size_t>(3 * n * (n + 1) * (n + 1)));
  EXPECT_EQ(straight.num_on_surface, 0);
  // The cube's boundary edges: 2 n (n + 1) a face, the 12 n on its edges counted twice.
  EXPECT_EQ(curved.num_on_surface, 6 * 2 * n * (n + 1) - 12 * n);
  EXPECT_EQ(curved.num_pulled_back, 0);
  EXPECT_EQ(curved.num_invalid, 0);
  double worst_straight = 0, worst_curved = 0;
  for (size_t e = 0; e < curved.edge_nodes.size(); ++e) {
    const double r = curved.edge_nodes[e].norm();
    if (std::abs(straight.edge_nodes[e].norm() - r) > 1e-12) {  // a projected node
      worst_curved = std::max(worst_curved, index.closest(curved.edge_nodes[e]).distance_squared);
      worst_straight = std::max(worst_straight, 1 - straight.edge_nodes[e].norm());
    }
  }
  EXPECT_LT(worst_curved, 1e-20);
  EXPECT_GT(worst_straight, 0.01);  // the straight midpoints were well inside
  for (size_t h = 0; h < ball.hexes.size(); ++h) {
    EXPECT_GT(min_quadratic_hex_jacobian(element(ball, curved, h)), 0) << "hex " << h;
  }
}

TEST(QuadraticHexes, FoldingProjectionsArePulledBack) {
  const HexMesh cube = test::structured_hex_grid(1, 1, 1);  // every node on the surface
  TriangleSurface far;  // a tiny triangle beside corner 6: every edge node would go there
  far.points = {Vec3(1.6, 1.6, 1.6), Vec3(1.61, 1.6, 1.6), Vec3(1.6, 1.61, 1.6)};
  far.triangles = {{0, 1, 2}};
  const ClosestPointIndex index(far);
  const SurfaceConstraint constraint{far, index};
  const QuadraticHexes q = quadratic_hexes(cube, &constraint);
  EXPECT_EQ(q.num_on_surface, 12);
  EXPECT_GT(q.num_pulled_back, 0);
  EXPECT_LE(q.num_pulled_back, 12);
  EXPECT_EQ(q.num_invalid, 0);
  EXPECT_GT(min_quadratic_hex_jacobian(element(cube, q, 0)), 0);
  // Some nodes still moved toward the triangle: pulled back, not reset.
  const QuadraticHexes straight = quadratic_hexes(cube, nullptr);
  double moved = 0;
  for (size_t e = 0; e < 12; ++e)
    moved = std::max(moved, (q.edge_nodes[e] - straight.edge_nodes[e]).norm());
  EXPECT_GT(moved, 0.01);
}

}  // namespace
}  // namespace femesh

#include "femesh/mesh/fill_transfinite.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "femesh/blocks/block_corners.hpp"

namespace femesh {
namespace {

std::vector<Vec3> grid_nodes(const BlockGrid& g, const auto& f) {
  std::vector<Vec3> x(g.num_nodes());
  for (Index k = 0; k < g.nk(); ++k)
    for (Index j = 0; j < g.nj(); ++j)
      for (Index i = 0; i < g.ni(); ++i)
        x[g.node(i, j, k)] = f(double(i) / g.div[0], double(j) / g.div[1], double(k) / g.div[2]);
  return x;
}

TEST(MeshTransfinite, FlatFacesReproduceTheTrilinearMap) {
  BlockCorners c;
  for (int i = 0; i < 8; ++i) {
    const auto& uvw = hex::kCornerUvw[i];
    c[i] = Vec3(uvw[0] * 2.0 + 0.3 * uvw[1] * uvw[2], uvw[1] * 1.5 - 0.2 * uvw[0],
                uvw[2] + 0.4 * uvw[0] * uvw[1]);
  }
  const BlockGrid g{{5, 4, 6}};
  const auto exact =
      grid_nodes(g, [&](double u, double v, double w) { return trilinear_point(c, u, v, w); });
  std::vector<Vec3> x = exact;
  for (Index k = 1; k < g.div[2]; ++k)
    for (Index j = 1; j < g.div[1]; ++j)
      for (Index i = 1; i < g.div[0]; ++i) x[g.node(i, j, k)] = Vec3(1e9, 1e9, 1e9);  // garbage
  fill_transfinite(g, x);
  for (size_t n = 0; n < x.size(); ++n) EXPECT_LT((x[n] - exact[n]).norm(), 1e-12) << n;
}

TEST(MeshTransfinite, KeepsBoundaryAndInterpolatesCurvedFaces) {
  // Boundary on a sphere-like blob: a map that is not trilinear. TFI must keep
  // every boundary node and reproduce any map that is a sum of functions each
  // depending on fewer than three parameters... here check a map linear in w
  // with curved (u,v) dependence, which the Boolean sum reproduces exactly.
  const BlockGrid g{{6, 5, 4}};
  auto f = [](double u, double v, double w) {
    return Vec3(std::sin(2 * u) + v * v, std::cos(v) * u, w * (1 + u * v));
  };
  const auto exact = grid_nodes(g, f);
  std::vector<Vec3> x = exact;
  for (Index k = 1; k < g.div[2]; ++k)
    for (Index j = 1; j < g.div[1]; ++j)
      for (Index i = 1; i < g.div[0]; ++i) x[g.node(i, j, k)] = Vec3::Zero();
  fill_transfinite(g, x);
  for (size_t n = 0; n < x.size(); ++n) EXPECT_LT((x[n] - exact[n]).norm(), 1e-12) << n;
}

}  // namespace
}  // namespace femesh

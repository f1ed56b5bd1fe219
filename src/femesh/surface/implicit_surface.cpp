#include "femesh/surface/implicit_surface.hpp"

#include <array>
#include <cmath>
#include <unordered_map>

#include "femesh/core/error.hpp"

namespace femesh {

TriangleSurface triangulate_implicit(const std::function<double(const Vec3&)>& f, const Bounds& box,
                                     double h) {
  if (!(h > 0) || box.empty())
    throw InputError("implicit surface", "needs a box and a spacing > 0");
  std::array<Index, 3> n{};
  for (int a = 0; a < 3; ++a) n[a] = static_cast<Index>(std::ceil(box.size()[a] / h)) + 1;
  const std::int64_t nx = n[0] + 1, ny = n[1] + 1, nz = n[2] + 1;
  auto id = [&](Index i, Index j, Index k) { return i + nx * (j + ny * std::int64_t(k)); };
  auto point = [&](Index i, Index j, Index k) { return Vec3(box.min + h * Vec3(i, j, k)); };
  std::vector<double> value(static_cast<size_t>(nx * ny * nz));
  for (Index k = 0; k < nz; ++k)
    for (Index j = 0; j < ny; ++j)
      for (Index i = 0; i < nx; ++i) {
        double v = f(point(i, j, k));
        if (v == 0) v = 1e-12;
        value[static_cast<size_t>(id(i, j, k))] = v;
      }
  TriangleSurface s;
  std::unordered_map<std::uint64_t, Index> on_edge;
  // The vertex on grid edge (a, b), created once.
  auto cut = [&](std::int64_t a, std::int64_t b, const Vec3& pa, const Vec3& pb) -> Index {
    const std::uint64_t key = a < b ? (std::uint64_t(a) << 32 | std::uint64_t(b))
                                    : (std::uint64_t(b) << 32 | std::uint64_t(a));
    const auto it = on_edge.find(key);
    if (it != on_edge.end()) return it->second;
    const double va = value[static_cast<size_t>(a)], vb = value[static_cast<size_t>(b)];
    const double t = va / (va - vb);
    const Index v = s.num_points();
    s.points.push_back(pa + t * (pb - pa));
    on_edge.emplace(key, v);
    return v;
  };
  // The six tetrahedra of a cube around its diagonal 0 -> 7 (corner c at
  // offset (c & 1, c >> 1 & 1, c >> 2 & 1)): paths 0 -> 7 along the axes.
  static constexpr int kTets[6][4] = {{0, 1, 3, 7}, {0, 3, 2, 7}, {0, 2, 6, 7},
                                      {0, 6, 4, 7}, {0, 4, 5, 7}, {0, 5, 1, 7}};
  for (Index k = 0; k + 1 < nz; ++k)
    for (Index j = 0; j + 1 < ny; ++j)
      for (Index i = 0; i + 1 < nx; ++i) {
        std::array<std::int64_t, 8> g;
        std::array<Vec3, 8> p;
        bool any_in = false, any_out = false;
        for (int c = 0; c < 8; ++c) {
          const Index di = c & 1, dj = c >> 1 & 1, dk = c >> 2 & 1;
          g[c] = id(i + di, j + dj, k + dk);
          p[c] = point(i + di, j + dj, k + dk);
          (value[static_cast<size_t>(g[c])] < 0 ? any_in : any_out) = true;
        }
        if (!any_in || !any_out) continue;
        for (const auto& tet : kTets) {
          std::array<int, 4> in{}, out{};
          int ni = 0, no = 0;
          for (int c : tet) (value[static_cast<size_t>(g[c])] < 0 ? in[ni++] : out[no++]) = c;
          if (ni == 0 || no == 0) continue;
          auto emit = [&](Index a, Index b, Index c, const Vec3& towards_out) {
            const Vec3 nrm = (s.points[b] - s.points[a]).cross(s.points[c] - s.points[a]);
            if (nrm.dot(towards_out) < 0) std::swap(b, c);
            s.triangles.push_back({a, b, c});
          };
          if (ni == 1 || no == 1) {
            // One corner apart: one triangle across its three edges.
            const int lone = ni == 1 ? in[0] : out[0];
            const std::array<int, 3> others = ni == 1 ? std::array<int, 3>{out[0], out[1], out[2]}
                                                      : std::array<int, 3>{in[0], in[1], in[2]};
            Index v[3];
            for (int q = 0; q < 3; ++q) v[q] = cut(g[lone], g[others[q]], p[lone], p[others[q]]);
            const Vec3 mid_others = (p[others[0]] + p[others[1]] + p[others[2]]) / 3.0;
            const Vec3 towards_out =
                ni == 1 ? Vec3(mid_others - p[lone]) : Vec3(p[lone] - mid_others);
            emit(v[0], v[1], v[2], towards_out);
          } else {
            // Two and two: a quad across the four edges between the pairs.
            const Index a = cut(g[in[0]], g[out[0]], p[in[0]], p[out[0]]);
            const Index b = cut(g[in[0]], g[out[1]], p[in[0]], p[out[1]]);
            const Index c = cut(g[in[1]], g[out[1]], p[in[1]], p[out[1]]);
            const Index d = cut(g[in[1]], g[out[0]], p[in[1]], p[out[0]]);
            const Vec3 towards_out = (p[out[0]] + p[out[1]] - p[in[0]] - p[in[1]]) / 2.0;
            emit(a, b, c, towards_out);
            emit(a, c, d, towards_out);
          }
        }
      }
  return s;
}

}  // namespace femesh

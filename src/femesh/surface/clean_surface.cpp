#include "femesh/surface/clean_surface.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <unordered_map>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

struct CellKey {
  std::int64_t x, y, z;
  bool operator==(const CellKey&) const = default;
};

struct CellKeyHash {
  std::size_t operator()(const CellKey& k) const {
    std::uint64_t h = static_cast<std::uint64_t>(k.x) * 0x9E3779B97F4A7C15ull;
    h ^= static_cast<std::uint64_t>(k.y) * 0xC2B2AE3D27D4EB4Full + (h << 6) + (h >> 2);
    h ^= static_cast<std::uint64_t>(k.z) * 0x165667B19E3779F9ull + (h << 6) + (h >> 2);
    return static_cast<std::size_t>(h);
  }
};

// For each point, the index of the point it is welded to (itself if kept).
// A grid of cells of the tolerance's size: a point within the tolerance of p
// lies in p's cell or one of its 26 neighbours.
std::vector<Index> weld_points(const std::vector<Vec3>& points, const Bounds& bounds,
                               double tolerance, Index& num_welded) {
  const Index n = static_cast<Index>(points.size());
  std::vector<Index> representative(n);
  num_welded = 0;
  const double diagonal = bounds.diagonal();
  if (!(diagonal > 0.0)) {  // all points coincide (or there are none)
    for (Index i = 0; i < n; ++i) representative[i] = 0;
    num_welded = std::max<Index>(n - 1, 0);
    return representative;
  }
  // Cells no smaller than 1e-15 × diagonal keep the cell coordinates in range.
  const double cell_size = std::max(tolerance, 1e-15 * diagonal);
  const double tolerance_squared = tolerance * tolerance;
  auto key_of = [&](const Vec3& p) {
    const Vec3 c = ((p - bounds.min) / cell_size).array().floor();
    return CellKey{static_cast<std::int64_t>(c.x()), static_cast<std::int64_t>(c.y()),
                   static_cast<std::int64_t>(c.z())};
  };
  std::unordered_map<CellKey, Index, CellKeyHash> first_in_cell;  // kept points only
  std::vector<Index> next_in_cell(n, -1);
  first_in_cell.reserve(points.size());
  for (Index i = 0; i < n; ++i) {
    const CellKey key = key_of(points[i]);
    Index found = -1;
    for (int dx = -1; dx <= 1 && found < 0; ++dx)
      for (int dy = -1; dy <= 1 && found < 0; ++dy)
        for (int dz = -1; dz <= 1 && found < 0; ++dz) {
          const auto it = first_in_cell.find({key.x + dx, key.y + dy, key.z + dz});
          if (it == first_in_cell.end()) continue;
          for (Index j = it->second; j >= 0; j = next_in_cell[j]) {
            if ((points[j] - points[i]).squaredNorm() <= tolerance_squared) {
              found = j;
              break;
            }
          }
        }
    if (found >= 0) {
      representative[i] = found;
      ++num_welded;
    } else {
      representative[i] = i;
      auto [it, inserted] = first_in_cell.try_emplace(key, i);
      if (!inserted) {
        next_in_cell[i] = it->second;
        it->second = i;
      }
    }
  }
  return representative;
}

}  // namespace

CleanedSurface clean_surface(const std::vector<Vec3>& points,
                             const std::vector<std::vector<Index>>& polygons,
                             const CleanSurfaceOptions& options) {
  if (!(options.weld_tolerance >= 0.0 && options.weld_tolerance < 1.0)) {
    throw InputError("weld_tolerance", "must be in [0, 1) (relative to the diagonal)");
  }
  if (!(options.area_tolerance >= 0.0 && options.area_tolerance < 1.0)) {
    throw InputError("area_tolerance", "must be in [0, 1) (relative to the squared diagonal)");
  }
  CleanedSurface result;
  SurfaceCleanReport& report = result.report;
  const Index num_points = static_cast<Index>(points.size());
  report.num_input_points = num_points;
  report.num_input_cells = static_cast<Index>(polygons.size());

  Bounds bounds;
  for (Index i = 0; i < num_points; ++i) {
    if (!points[i].allFinite()) {
      throw InputError("clean_surface",
                       "point " + std::to_string(i) + " has a non-finite coordinate");
    }
    bounds.add(points[i]);
  }
  const double diagonal = bounds.diagonal();
  report.weld_tolerance = options.weld_tolerance * diagonal;
  const std::vector<Index> representative =
      weld_points(points, bounds, report.weld_tolerance, report.num_welded_points);

  // Triangles in welded indices; polygons split into fans.
  const double min_double_area = 2.0 * options.area_tolerance * diagonal * diagonal;
  std::vector<Tri> triangles;
  triangles.reserve(polygons.size());
  for (std::size_t c = 0; c < polygons.size(); ++c) {
    const auto& polygon = polygons[c];
    for (const Index i : polygon) {
      if (i < 0 || i >= num_points) {
        throw InputError("clean_surface", "polygon " + std::to_string(c) + " refers to point " +
                                              std::to_string(i) + " of " +
                                              std::to_string(num_points));
      }
    }
    if (polygon.size() < 3) {
      ++report.num_dropped_triangles;
      continue;
    }
    if (polygon.size() > 3) ++report.num_split_polygons;
    for (std::size_t k = 1; k + 1 < polygon.size(); ++k) {
      const Tri t{representative[polygon[0]], representative[polygon[k]],
                  representative[polygon[k + 1]]};
      const bool repeated = t[0] == t[1] || t[1] == t[2] || t[2] == t[0];
      if (repeated || (points[t[1]] - points[t[0]]).cross(points[t[2]] - points[t[0]]).norm() <=
                          min_double_area) {
        ++report.num_dropped_triangles;
        continue;
      }
      triangles.push_back(t);
    }
  }

  // Duplicates: sort the triangles by their sorted corners, keep the first of each.
  std::vector<std::pair<Tri, Index>> sorted(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    Tri key = triangles[t];
    std::sort(key.begin(), key.end());
    sorted[t] = {key, static_cast<Index>(t)};
  }
  std::sort(sorted.begin(), sorted.end());
  std::vector<char> keep(triangles.size(), 1);
  for (std::size_t k = 1; k < sorted.size(); ++k) {
    if (sorted[k].first == sorted[k - 1].first) {
      keep[sorted[k].second] = 0;
      ++report.num_dropped_triangles;
    }
  }

  // Renumber the used points in input order.
  std::vector<Index> new_index(num_points, -1);
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (!keep[t]) continue;
    for (const Index i : triangles[t]) new_index[i] = 0;
  }
  TriangleSurface& surface = result.surface;
  for (Index i = 0; i < num_points; ++i) {
    if (new_index[i] < 0) continue;
    new_index[i] = static_cast<Index>(surface.points.size());
    surface.points.push_back(points[i]);
  }
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    if (!keep[t]) continue;
    const Tri& tri = triangles[t];
    surface.triangles.push_back({new_index[tri[0]], new_index[tri[1]], new_index[tri[2]]});
  }
  return result;
}

}  // namespace femesh

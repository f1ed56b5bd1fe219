// Shared helpers of the surface tests: small generated surfaces, the shared
// test data, and a temporary directory per test.
#pragma once

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <string>
#include <utility>

#include "femesh/surface/triangle_surface.hpp"

namespace femesh::testing_util {

// Path of a file of the shared test data (FEMESH_SHARED_DATA/relative).
inline std::filesystem::path shared_data(const std::string& relative) {
  return std::filesystem::path(FEMESH_SHARED_DATA) / relative;
}

// Skips the test when a shared data file is absent.
#define FEMESH_SKIP_IF_MISSING(path)                                                         \
  if (!std::filesystem::exists(path)) {                                                      \
    GTEST_SKIP() << "shared test data missing: " << (path).string()                          \
                 << " (FEMESH_SHARED_DATA points at /work/shared/data beside the checkout)"; \
  }

// An empty directory for this test, removed at the end of the test.
class TempDir {
 public:
  TempDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::path(::testing::TempDir()) /
            ("femesh_" + std::string(info->test_suite_name()) + "_" + info->name());
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

// The cube [0, size]^3 as 12 outward triangles.
inline TriangleSurface make_cube(double size = 1.0, Vec3 origin = Vec3::Zero()) {
  TriangleSurface s;
  for (int k = 0; k < 8; ++k) {
    s.points.push_back(origin + size * Vec3(k & 1, (k >> 1) & 1, (k >> 2) & 1));
  }
  // Faces as quads, counter-clockwise seen from outside.
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4},
                           {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    s.triangles.push_back({q[0], q[1], q[2]});
    s.triangles.push_back({q[0], q[2], q[3]});
  }
  return s;
}

// An icosahedron subdivided `levels` times, projected on the sphere.
inline TriangleSurface make_icosphere(double radius, int levels, Vec3 center = Vec3::Zero()) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  TriangleSurface s;
  s.points = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
              {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  s.triangles = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                 {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                 {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                 {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : s.points) p.normalize();
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<Index, Index>, Index> middle;
    auto mid = [&](Index a, Index b) {
      const auto key = std::minmax(a, b);
      auto [it, inserted] = middle.try_emplace(key, s.num_points());
      if (inserted) s.points.push_back((s.points[a] + s.points[b]).normalized());
      return it->second;
    };
    std::vector<Tri> finer;
    for (const Tri& f : s.triangles) {
      const Index ab = mid(f[0], f[1]), bc = mid(f[1], f[2]), ca = mid(f[2], f[0]);
      finer.push_back({f[0], ab, ca});
      finer.push_back({f[1], bc, ab});
      finer.push_back({f[2], ca, bc});
      finer.push_back({ab, bc, ca});
    }
    s.triangles = std::move(finer);
  }
  for (auto& p : s.points) p = center + radius * p;
  return s;
}

}  // namespace femesh::testing_util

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
#include "support/icosphere.hpp"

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

using test::make_icosphere;

}  // namespace femesh::testing_util

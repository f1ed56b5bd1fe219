// Basic value types shared by every area of femesh.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products everywhere
#include <array>
#include <cstdint>
#include <limits>

namespace femesh {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

// Indices of nodes, points and elements. 32 bits hold 2^31 items, far beyond
// the memory limit of a mesh, and halve the size of connectivity arrays.
using Index = std::int32_t;

using Tri = std::array<Index, 3>;
using Hex = std::array<Index, 8>;

// An axis-aligned bounding box.
struct Bounds {
  Vec3 min{Vec3::Constant(std::numeric_limits<double>::infinity())};
  Vec3 max{Vec3::Constant(-std::numeric_limits<double>::infinity())};

  void add(const Vec3& p) {
    min = min.cwiseMin(p);
    max = max.cwiseMax(p);
  }
  bool empty() const { return !(min.array() <= max.array()).all(); }
  Vec3 size() const { return max - min; }
  Vec3 center() const { return 0.5 * (min + max); }
  double diagonal() const { return empty() ? 0.0 : size().norm(); }
};

}  // namespace femesh

// A CT image held once in memory: voxel values and full physical geometry.
//
// Voxels are one contiguous float array, i fastest, then j, then k
// (values[i + nx * (j + ny * k)]), in Hounsfield units after the file's
// rescale (slope, intercept) has been applied. float holds every int16 and
// int32 HU exactly (|HU| < 2^24) at 4 bytes a voxel: a 512^3 image is 512 MB.
//
// Geometry is in femesh's image frame, LPS (DICOM's and ITK's patient frame:
// +x towards the patient's left, +y posterior, +z superior), millimetres:
//   physical(i, j, k) = origin + direction * diag(spacing) * (i, j, k)
// for the centre of voxel (i, j, k). `direction`'s columns are the unit
// physical directions of the index axes; it may flip or permute axes (any
// orthonormal matrix; det -1 allowed). Readers (read_image.hpp) convert files
// stored in RAS (NIfTI) into LPS; image_frame.hpp converts between frames.
//
// The image covers the box of its voxels: centres +- half a voxel along each
// index axis. Sampling (sample_elements.hpp) interpolates trilinearly between
// centres and holds the edge value in the outer half voxel.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

struct CtImage {
  std::array<Index, 3> dims{0, 0, 0};  // nx, ny, nz
  Vec3 origin = Vec3::Zero();          // centre of voxel (0,0,0), LPS mm
  Vec3 spacing = Vec3::Ones();         // > 0, mm, along i, j, k
  Mat3 direction = Mat3::Identity();   // orthonormal, columns = index axes in LPS
  std::vector<float> values;           // nx * ny * nz HU

  std::int64_t num_voxels() const { return std::int64_t{dims[0]} * dims[1] * dims[2]; }
  std::int64_t linear_index(Index i, Index j, Index k) const {
    return i + std::int64_t{dims[0]} * (j + std::int64_t{dims[1]} * k);
  }
  float at(Index i, Index j, Index k) const { return values[linear_index(i, j, k)]; }

  // direction * diag(spacing): continuous index -> physical offset.
  Mat3 index_to_physical_matrix() const { return direction * spacing.asDiagonal(); }
  Vec3 index_to_physical(const Vec3& ijk) const {
    return origin + index_to_physical_matrix() * ijk;
  }
  // The inverse map (continuous index of a physical point).
  Vec3 physical_to_index(const Vec3& p) const {
    return spacing.cwiseInverse().asDiagonal() * (direction.transpose() * (p - origin));
  }

  // Axis-aligned physical bounds of the image's box (voxel centres +- half a
  // voxel), in LPS.
  Bounds physical_bounds() const;
};

}  // namespace femesh

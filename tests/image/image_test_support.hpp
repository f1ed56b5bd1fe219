// Synthetic CT images for the image tests: exact values from a function of
// the voxel index, any geometry.
#pragma once

#include <functional>

#include "femesh/image/ct_image.hpp"
#include "femesh/image/density_modulus.hpp"

namespace femesh::test {

inline CtImage make_image(std::array<Index, 3> dims, const Vec3& spacing, const Vec3& origin,
                          const Mat3& direction,
                          const std::function<float(Index, Index, Index)>& value) {
  CtImage im;
  im.dims = dims;
  im.spacing = spacing;
  im.origin = origin;
  im.direction = direction;
  im.values.resize(static_cast<size_t>(im.num_voxels()));
  for (Index k = 0; k < dims[2]; ++k)
    for (Index j = 0; j < dims[1]; ++j)
      for (Index i = 0; i < dims[0]; ++i) im.values[im.linear_index(i, j, k)] = value(i, j, k);
  return im;
}

// rho = 0.0008 HU (clamped at 0), Morgan's femoral neck law, E >= 1 MPa.
inline DensityModulus test_density_modulus() {
  DensityModulus dm;
  dm.calibration = {.alpha = 0.0, .beta = 0.0008, .min_density = 0.0};
  dm.law = {.a = 0.0, .b = 6850.0, .c = 1.49, .min_modulus = 1.0};
  return dm;
}

}  // namespace femesh::test

// Synthetic CT images for the image tests: exact values from a function of
// the voxel index, any geometry.
#pragma once

#include <filesystem>
#include <fstream>
#include <functional>

#include "femesh/image/ct_image.hpp"
#include "femesh/image/density_modulus.hpp"

namespace femesh::test {

// Writes `im` as a MetaImage (.mha, float voxels, its direction as TransformMatrix).
inline void write_mha(const std::filesystem::path& path, const CtImage& im) {
  std::ofstream out(path, std::ios::binary);
  out << "ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n";
  out << "TransformMatrix =";
  for (int axis = 0; axis < 3; ++axis)
    for (int r = 0; r < 3; ++r) out << " " << im.direction(r, axis);
  out << "\nOffset = " << im.origin[0] << " " << im.origin[1] << " " << im.origin[2] << "\n";
  out << "ElementSpacing = " << im.spacing[0] << " " << im.spacing[1] << " " << im.spacing[2]
      << "\nDimSize = " << im.dims[0] << " " << im.dims[1] << " " << im.dims[2]
      << "\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n";
  out.write(reinterpret_cast<const char*>(im.values.data()),
            static_cast<std::streamsize>(im.values.size() * sizeof(float)));
}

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

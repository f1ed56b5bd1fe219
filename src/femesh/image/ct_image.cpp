// Physical bounds of a CT image; see ct_image.hpp.
#include "femesh/image/ct_image.hpp"

namespace femesh {

Bounds CtImage::physical_bounds() const {
  Bounds b;
  if (num_voxels() == 0) return b;
  for (int c = 0; c < 8; ++c) {
    const Vec3 ijk((c & 1) ? dims[0] - 0.5 : -0.5, (c & 2) ? dims[1] - 0.5 : -0.5,
                   (c & 4) ? dims[2] - 0.5 : -0.5);
    b.add(index_to_physical(ijk));
  }
  return b;
}

}  // namespace femesh

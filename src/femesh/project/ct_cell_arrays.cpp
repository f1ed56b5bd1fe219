// See ct_cell_arrays.hpp.
#include "femesh/project/ct_cell_arrays.hpp"

#include <algorithm>
#include <cmath>

namespace femesh {

VtuWriteOptions CtCellArrays::options() const {
  VtuWriteOptions o;
  if (!hu.empty()) {
    o.cell_arrays = {{"hu", 1, &hu},
                     {"density", 1, &density},
                     {"modulus", 1, &modulus},
                     {"num_voxels", 1, &num_voxels}};
  }
  return o;
}

CtCellArrays ct_cell_arrays(const ProjectModelBuild& b) {
  CtCellArrays a;
  const bool any = std::any_of(b.parts.begin(), b.parts.end(),
                               [](const PartBuild& p) { return p.ct.has_value(); });
  if (!any) return a;
  const auto n = static_cast<size_t>(b.model.num_elements());
  a.hu.assign(n, NAN);
  a.density.assign(n, NAN);
  a.modulus.assign(n, NAN);
  a.num_voxels.assign(n, -1);
  for (const PartBuild& part : b.parts) {
    if (!part.ct) continue;
    const FePart& fp = *std::find_if(b.model.parts.begin(), b.model.parts.end(),
                                     [&](const FePart& x) { return x.name == part.name; });
    const ElementCtValues& v = part.ct->values;
    const auto first = static_cast<size_t>(fp.first_element);
    std::copy(v.hu.begin(), v.hu.end(), a.hu.begin() + first);
    std::copy(v.density.begin(), v.density.end(), a.density.begin() + first);
    std::copy(v.modulus.begin(), v.modulus.end(), a.modulus.begin() + first);
    std::copy(v.num_voxels.begin(), v.num_voxels.end(), a.num_voxels.begin() + first);
  }
  return a;
}

}  // namespace femesh

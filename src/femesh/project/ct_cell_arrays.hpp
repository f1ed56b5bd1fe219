// The CT values of a project model's parts as model-wide cell arrays for the
// .vtu (hu, density, modulus, num_voxels), so ParaView colours the whole
// model by them: `femesh project build -o x.vtu` and the editor's export.
// Elements of parts without CT materials get NaN (num_voxels -1). Empty when
// no part has any. Cost: O(#elements).
#pragma once

#include <cstdint>
#include <vector>

#include "femesh/io/write_vtu.hpp"
#include "femesh/project/build_project_model.hpp"

namespace femesh {

struct CtCellArrays {
  std::vector<double> hu, density, modulus;
  std::vector<std::int32_t> num_voxels;
  // Views of the arrays above (valid while this value lives where it is).
  VtuWriteOptions options() const;
};

CtCellArrays ct_cell_arrays(const ProjectModelBuild& b);

}  // namespace femesh

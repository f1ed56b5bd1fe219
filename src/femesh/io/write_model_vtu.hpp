// Writing an FE model as a VTK XML unstructured grid (.vtu), atomically, for
// ParaView and meshio: the mesh with its parts, sets and materials as arrays.
//
//   points       every part's nodes (#N float64, model order)
//   cells        every part's elements in model order: VTK_HEXAHEDRON, or
//                VTK_QUADRATIC_HEXAHEDRON for C3D20 / C3D20R (same node order)
//   cell data    "part_id" (int32, index into model.parts), "block_id" (int32,
//                the building block, -1 unknown), "material_id" (int32, index
//                into model.materials through the sections, -1 none), and one
//                uint8 0/1 array per element set, named as the set
//   point data   one uint8 0/1 array per node set, named as the set
// Binary, appended raw (no compression), 64-bit headers, 32-bit ids.
//
// Input: a model passing check_fe_model. Throws InputError naming `path` for a
// bad model, an element set named part_id, block_id or material_id, or when
// VTK fails to write; no file is left behind then.
// Cost: O(#N + #E * (1 + #sets)); one copy of the connectivity for VTK.
#pragma once

#include <filesystem>

#include "femesh/io/write_vtu.hpp"
#include "femesh/model/fe_model.hpp"

namespace femesh {

// options: compression, and extra arrays over the model's elements / nodes
// (e.g. the CT values of `femesh project build`).
void write_model_vtu(const std::filesystem::path& path, const FeModel& model,
                     const VtuWriteOptions& options = {});

}  // namespace femesh

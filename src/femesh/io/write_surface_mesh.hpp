// The exterior of a part as a surface mesh, the surface-only output IA-FEMesh
// offered: the boundary faces of the part's elements (corners only), as quads
// or as triangles (each quad split along its shorter diagonal), outward.
//
// Formats, by the extension of `path`:
//   .inp  *NODE and *ELEMENT, TYPE=S4 (quads) or S3 (triangles),
//         ELSET=<part>_shell: shell elements for Abaqus / CalculiX, which
//         need a *SHELL SECTION with a thickness to be solved
//   .stl  binary STL, triangles (always split), float32
//   .vtp  VTK XML polydata, quads or triangles, binary
// Node ids of the .inp are the surface's own (1..#points), in the order of
// the part's nodes; `point_node` maps them back to model node indices.
//
// Input: model passing check_fe_model, part < #parts. Throws InputError
// naming `path` for an unknown extension, a bad model or a failed write.
// Cost: O(#E log #E) (boundary faces).
#pragma once

#include <array>
#include <filesystem>
#include <vector>

#include "femesh/model/fe_model.hpp"

namespace femesh {

enum class SurfaceElementShape { quads, triangles };

struct PartExterior {
  std::vector<Vec3> points;                     // #P
  std::vector<Index> point_node;                // #P: model node index of each point
  std::vector<std::array<Index, 4>> quads;      // outward, into points (quads shape)
  std::vector<std::array<Index, 3>> triangles;  // outward, into points (triangles shape)
};

PartExterior part_exterior(const FeModel& model, Index part, SurfaceElementShape shape);

void write_surface_mesh(const std::filesystem::path& path, const FeModel& model, Index part,
                        SurfaceElementShape shape = SurfaceElementShape::quads);

}  // namespace femesh

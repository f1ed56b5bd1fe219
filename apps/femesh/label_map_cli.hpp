// `femesh info` and `femesh mesh` on label maps (segmentations): the label
// table, and meshing labels as parts. The library does the work
// (image/label_map.hpp, image/label_surface.hpp, mesh/mesh_surface.hpp).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cli_common.hpp"
#include "femesh/image/label_map.hpp"
#include "femesh/image/label_surface.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/model/fe_model.hpp"

namespace femesh::cli {

// An image `femesh info` lists labels of without being asked (--labels):
// non-negative integer values, at most 1000 different ones (a CT image has
// thousands of HU values, many negative).
bool looks_like_label_map(const CtImage& image);

// [{"label", "voxels", "volume", "bounds": [[min], [max]]}, ...]
nlohmann::json labels_json(const LabelMapSummary& summary);
// One line per label: label, voxels, volume mm^3, LPS bounds.
std::string label_table(const LabelMapSummary& summary);

struct LabelMeshJob {
  std::string file;                  // the label map
  std::vector<std::int32_t> labels;  // one part each, in this order
  LabelSurfaceOptions surface{};
  std::vector<std::string> outputs;
  std::vector<std::string> skins;
  bool skin_triangles = false;
  ElementType element_type = ElementType::C3D8;
};

// Reads the label map, checks every label is present (one line naming the
// file and the labels present otherwise), extracts and meshes each label,
// writes the outputs (one label: as `femesh mesh SURFACE`; several: one model
// with a part "label_N" per label) and prints the summary or --json.
// Returns the number of invalid hexes over every part (warned about on
// stderr, as for a surface), for the caller's exit status.
Index run_label_mesh(const LabelMeshJob& job, const MeshSurfaceOptions& options, PhaseLog& log,
                     const CommonFlags& flags);

// `femesh project new LABELS --label N`: a project stores a surface file, so
// the label's surface is written as <the project's folder>/<label map
// name>_label_N.stl (refused if that exists, unless `force`) and its path
// returned. Errors as run_label_mesh.
std::string label_surface_path_for_project(const std::string& label_map, std::int32_t label,
                                           const std::string& project);
std::string write_label_surface_for_project(const std::string& label_map,
                                            const std::vector<std::int32_t>& labels,
                                            const LabelSurfaceOptions& options,
                                            const std::string& project, bool force);

}  // namespace femesh::cli

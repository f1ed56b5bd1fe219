// A project's parts meshed and its model definition evaluated: the FeModel a
// solver deck is written from (`femesh project build`), or a check that an
// edit's selections are non-empty on the mesh (the model verbs).
//
// Each part is built as build_project builds a one-part project (its own
// surface, scale, blocks and meshing options, mesh/build_project.hpp), then
// evaluate_model (model/evaluate_model.hpp) appends the parts in project order
// and evaluates the definition. For C3D20 / C3D20R parts the surface is read
// once more to put the boundary mid-edge nodes on it.
//
// A part with CT materials (ProjectPart::materials, image/ct_materials.hpp)
// then gets them: its image (relative to the project file) read once for all
// parts that name it, every element sampled, the moduli binned, and one
// element set, material and section per bin in place of the part's sections
// (image/ct_material_sections.hpp). A mesh outside its image is refused,
// naming "FILE#/parts/<i>/materials" and both boxes.
//
// options.parts names the parts to build (empty: all): an edit of one part's
// sets meshes only that part, and items of the other parts are skipped.
// Errors (InputError): those of build_project (naming the surface file, the
// meshing option, the block) and of evaluate_model (naming the set, surface,
// material, step). Meshing-option errors of a part other than the first name
// the project file and "#/meshing/KEY" (the key within that part).
// Cost: one build per part (seconds for a bone at 1 mm) plus O(model size).
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "femesh/image/ct_materials.hpp"
#include "femesh/model/fe_model.hpp"
#include "femesh/project/build_project.hpp"

namespace femesh {

struct ProjectModelBuildOptions {
  std::vector<std::string> parts;  // the parts to build; empty: every part
  bool for_solving = false;        // refuse steps with nothing in them
};

struct PartBuild {
  std::string name;
  ProjectBuildResult result;
  std::optional<CtMaterialSettings> ct_settings;  // as applied, image path resolved
  std::optional<CtMaterialsResult> ct;            // the part's CT materials, if it has them
};

struct ProjectModelBuild {
  std::vector<PartBuild> parts;  // the parts built, in project order
  FeModel model;
};

ProjectModelBuild build_project_model(const ProjectFile& p,
                                      const std::filesystem::path& project_path, PhaseLog& log,
                                      const ProjectModelBuildOptions& options = {});

}  // namespace femesh

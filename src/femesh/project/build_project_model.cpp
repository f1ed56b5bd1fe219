// See build_project_model.hpp.
#include "femesh/project/build_project_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "femesh/core/error.hpp"
#include "femesh/model/check_model_definition.hpp"
#include "femesh/model/ct_material_sections.hpp"
#include "femesh/model/evaluate_model.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/read_surface.hpp"

namespace femesh {

namespace {

bool quadratic(ElementType t) { return nodes_per_element(t) == 20; }

// The part's CT settings with the image path resolved against the project's folder.
CtMaterialSettings part_ct_settings(const ProjectFile& p, Index part,
                                    const std::filesystem::path& project_path,
                                    std::string& pointer) {
  pointer = "/parts/" + std::to_string(part) + "/materials";
  CtMaterialSettings s =
      ct_material_settings_from_json(p.part(part).materials, project_path.string(), pointer);
  const std::filesystem::path image = s.image;
  if (image.is_relative()) s.image = (project_path.parent_path() / image).lexically_normal();
  return s;
}

// A surface and its index, kept alive while the model is evaluated.
struct HeldSurface {
  LoadedSurface loaded;
  std::optional<ClosestPointIndex> index;
  std::optional<SurfaceConstraint> constraint;
};

}  // namespace

ProjectModelBuild build_project_model(const ProjectFile& p,
                                      const std::filesystem::path& project_path, PhaseLog& log,
                                      const ProjectModelBuildOptions& options) {
  for (const std::string& name : options.parts) {
    if (p.find_part(name) < 0) {
      throw InputError(project_path.string(), fmt::format("has no part '{}'", name));
    }
  }
  // The definition's own errors first, before seconds of meshing.
  check_model_definition(p.model, p.part_names(), {.for_solving = options.for_solving});
  ProjectModelBuild out;
  std::vector<std::unique_ptr<HeldSurface>> surfaces;
  for (Index i = 0; i < p.num_parts(); ++i) {
    const ProjectPart& part = p.part(i);
    if (!options.parts.empty() &&
        std::find(options.parts.begin(), options.parts.end(), part.name) == options.parts.end()) {
      continue;
    }
    ProjectFile one;
    static_cast<ProjectPart&>(one) = part;
    out.parts.push_back(
        {part.name, build_project(one, project_path, log), std::nullopt, std::nullopt});
    std::unique_ptr<HeldSurface> held;
    if (quadratic(part.element_type)) {
      if (const auto path = project_surface_path(one, project_path)) {
        held = std::make_unique<HeldSurface>();
        held->loaded = log.run("read surface for mid-edge nodes",
                               [&] { return read_surface(*path, {.scale = part.scale}); });
        held->index.emplace(held->loaded.surface);
        held->constraint.emplace(SurfaceConstraint{held->loaded.surface, *held->index});
      }
    }
    surfaces.push_back(std::move(held));
  }
  std::vector<MeshedPart> meshed;
  for (size_t k = 0; k < out.parts.size(); ++k) {
    const PartBuild& b = out.parts[k];
    const ProjectPart& part = p.part(p.find_part(b.name));
    meshed.push_back({b.name, part.element_type, &b.result.mesh, b.result.exterior_faces,
                      surfaces[k] ? &*surfaces[k]->constraint : nullptr});
  }
  out.model = log.run("evaluate model", [&] {
    return evaluate_model(meshed, p.model,
                          {.all_parts = p.part_names(),
                           .for_solving = options.for_solving,
                           .heading = "femesh project " + project_path.filename().string()});
  });
  CtImageCache images;
  for (PartBuild& b : out.parts) {
    const Index i = p.find_part(b.name);
    if (p.part(i).materials.is_null()) continue;
    std::string pointer;
    b.ct_settings = part_ct_settings(p, i, project_path, pointer);
    const CtMaterialSettings& s = *b.ct_settings;
    const ImageReadResult& image =
        log.run("read image", [&] { return std::cref(images.get(s.image, s.image_frame)); });
    try {
      b.ct = log.run("CT materials of " + b.name,
                     [&] { return compute_ct_materials(b.result.mesh, s, image); });
    } catch (const InputError& e) {
      throw InputError(project_path.string() + "#" + pointer, e.what());
    }
    const auto fp = std::find_if(out.model.parts.begin(), out.model.parts.end(),
                                 [&](const FePart& x) { return x.name == b.name; });
    assign_ct_materials(out.model, static_cast<size_t>(fp - out.model.parts.begin()),
                        b.ct->bins.element_bin, b.ct->bins.bins, {.density = s.density});
  }
  return out;
}

}  // namespace femesh

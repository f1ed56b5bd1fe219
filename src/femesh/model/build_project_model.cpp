// See build_project_model.hpp.
#include "femesh/model/build_project_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <memory>
#include <optional>

#include "femesh/core/error.hpp"
#include "femesh/model/check_model_definition.hpp"
#include "femesh/model/evaluate_model.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/read_surface.hpp"

namespace femesh {

namespace {

bool quadratic(ElementType t) { return nodes_per_element(t) == 20; }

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
    out.parts.push_back({part.name, build_project(one, project_path, log)});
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
  return out;
}

}  // namespace femesh

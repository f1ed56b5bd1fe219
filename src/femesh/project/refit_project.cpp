// See refit_project.hpp.
#include "femesh/project/refit_project.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "femesh/blocks/edits.hpp"
#include "femesh/core/error.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/surface/read_surface.hpp"

namespace femesh {

namespace fs = std::filesystem;

namespace {

Point3 to_point(const Vec3& v) { return {v[0], v[1], v[2]}; }
Vec3 to_vec(const Point3& p) { return {p[0], p[1], p[2]}; }

// The bounding box of the 8 mapped corners of [min, max].
std::pair<Point3, Point3> map_box(const SurfaceMap& m, const Point3& lo, const Point3& hi) {
  Bounds b;
  for (int c = 0; c < 8; ++c) {
    const Vec3 x((c & 1) ? hi[0] : lo[0], (c & 2) ? hi[1] : lo[1], (c & 4) ? hi[2] : lo[2]);
    b.add(m(x));
  }
  return {to_point(b.min), to_point(b.max)};
}

double length_scale(const SurfaceMap& m, const Vec3& x) {
  return std::cbrt(std::abs(m.volume_scale(x)));
}

void map_model(ModelDefinition& model, const std::string& part, const SurfaceMap& m) {
  for (NodeSetDef& d : model.node_sets) {
    if (d.part != part) continue;
    if (auto* box = std::get_if<node_rule::Box>(&d.rule)) {
      std::tie(box->min, box->max) = map_box(m, box->min, box->max);
    } else if (auto* s = std::get_if<node_rule::Sphere>(&d.rule)) {
      s->radius *= length_scale(m, to_vec(s->centre));
      s->centre = to_point(m(to_vec(s->centre)));
    } else if (auto* n = std::get_if<node_rule::Nearest>(&d.rule)) {
      n->point = to_point(m(to_vec(n->point)));
    }
  }
  for (ElementSetDef& d : model.element_sets) {
    if (d.part != part) continue;
    if (auto* box = std::get_if<element_rule::Box>(&d.rule)) {
      std::tie(box->min, box->max) = map_box(m, box->min, box->max);
    }
  }
  for (SurfaceDef& d : model.surfaces) {
    if (d.part != part) continue;
    if (auto* box = std::get_if<surface_rule::Box>(&d.rule)) {
      std::tie(box->min, box->max) = map_box(m, box->min, box->max);
    }
  }
}

// A path stored in the template (relative to its directory) re-expressed for
// a project written at `output_path`.
std::string rebase(const std::string& stored, const fs::path& template_path,
                   const fs::path& output_path) {
  fs::path p(stored);
  if (p.is_relative()) p = template_path.parent_path() / p;
  return path_for_project(p, output_path.empty() ? fs::path("x") : output_path);
}

std::string history_note(const History& h) {
  std::map<std::string, int> counts;
  for (const HistoryStep& s : h.steps()) {
    for (const Edit& e : s.edits) ++counts[edit_type_name(e)];
  }
  std::string edits;
  for (const auto& [name, n] : counts)
    edits += fmt::format("{}{} x{}", edits.empty() ? "" : ", ", name, n);
  return fmt::format("template history: {} steps (at step {}){}{}", h.steps().size(), h.cursor(),
                     edits.empty() ? "" : ": ", edits);
}

}  // namespace

RefitResult refit_project(const fs::path& template_path, const fs::path& surface_path,
                          const RefitOptions& options, const fs::path& output_path) {
  if (!(options.scale > 0) || !std::isfinite(options.scale)) {
    throw InputError("--scale", "must be positive");
  }
  const ProjectFile t = read_project(template_path);
  const std::optional<fs::path> t_surface = project_surface_path(t, template_path);
  if (!t_surface) {
    throw InputError(template_path.string(), "has no surface to register: a template needs one");
  }
  const LoadedSurface source = read_surface(*t_surface, {.scale = t.scale});
  const LoadedSurface target = read_surface(surface_path, {.scale = options.scale});
  if (target.surface.triangles.empty()) throw InputError(surface_path.string(), "has no triangles");
  RegistrationOptions ro = options.registration;
  ro.deform = options.deform;
  RefitResult out;
  out.report.template_path = template_path.string();
  out.report.surface_path = surface_path.string();
  out.report.registration = register_surfaces(source.surface, target.surface, ro);
  const Registration& reg = out.report.registration;

  // Refuse fits that fail.
  const double size = reg.target_size;
  const double stretch_hi = reg.stretch.maxCoeff(), stretch_lo = reg.stretch.minCoeff();
  const std::string where = surface_path.string();
  if (stretch_hi > options.max_stretch || stretch_lo < 1 / options.max_stretch) {
    throw InputError(where, fmt::format("does not fit the template {}: the affine map stretches "
                                        "{:.2f} to {:.2f} (allowed {:.2f} to {:.2f}); a different "
                                        "bone?",
                                        template_path.string(), stretch_lo, stretch_hi,
                                        1 / options.max_stretch, options.max_stretch));
  }
  if (reg.residual.mean > options.max_mean_residual * size ||
      reg.residual.max > options.max_max_residual * size) {
    const bool mirror = reg.mirrored_mean < reg.axes.mean;
    throw InputError(
        where, fmt::format("does not fit the template {}: residual mean {:.3g}, max {:.3g} "
                           "(allowed {:.3g}, {:.3g}: {} and {} of the surface's size {:.3g}){}",
                           template_path.string(), reg.residual.mean, reg.residual.max,
                           options.max_mean_residual * size, options.max_max_residual * size,
                           options.max_mean_residual, options.max_max_residual, size,
                           mirror ? "; its mirror image fits better: a left bone against a "
                                    "right one?"
                                  : "; a different bone?"));
  }

  // Map the first part's blocks; keep the rest.
  ProjectFile p = t;
  BlockStructure s = t.blocks();
  for (VertexId id : s.vertex_ids()) {
    Vertex& v = s.vertex(id);
    v.position = reg.map(v.position);
    ++out.report.vertices_mapped;
  }
  out.report.history_steps = t.history.steps().size();
  p.history = History(std::move(s));
  p.surface = path_for_project(surface_path, output_path.empty() ? fs::path("x") : output_path);
  p.scale = options.scale;
  for (Index i = 1; i < p.num_parts(); ++i) {
    ProjectPart& part = p.part(i);
    if (part.surface) part.surface = rebase(*part.surface, template_path, output_path);
  }
  for (Index i = 0; i < p.num_parts(); ++i) {
    ProjectPart& part = p.part(i);
    if (part.materials.is_object() && part.materials.contains("image") &&
        part.materials["image"].is_string()) {
      part.materials["image"] =
          rebase(part.materials["image"].get<std::string>(), template_path, output_path);
    }
  }
  map_model(p.model, t.name, reg.map);
  p.notes.push_back(fmt::format(
      "re-fitted from template {} to {} (scale {}): residual mean {:.4g}, max {:.4g}{}",
      template_path.string(), surface_path.string(), options.scale, reg.residual.mean,
      reg.residual.max, reg.deformed && !reg.map.tps_centres.empty() ? ", thin-plate spline" : ""));
  p.notes.push_back(history_note(t.history));
  out.project = std::move(p);
  return out;
}

nlohmann::json to_json(const RefitReport& r) {
  const Registration& g = r.registration;
  auto res = [](const StageResidual& s) {
    return nlohmann::json{{"mean", s.mean}, {"max", s.max}};
  };
  nlohmann::json j = {{"template", r.template_path},
                      {"surface", r.surface_path},
                      {"scale", g.scale},
                      {"stretch", {g.stretch[0], g.stretch[1], g.stretch[2]}},
                      {"residual", res(g.residual)},
                      {"stages",
                       {{"principal_axes", res(g.axes)},
                        {"similarity", res(g.similarity)},
                        {"affine", res(g.affine)}}},
                      {"mirrored_start_mean", g.mirrored_mean},
                      {"surface_size", g.target_size},
                      {"deformed", !g.map.tps_centres.empty()},
                      {"vertices_mapped", r.vertices_mapped},
                      {"template_history_steps", r.history_steps}};
  if (g.deformed) j["stages"]["thin_plate_spline"] = res(*g.deformed);
  nlohmann::json lin = nlohmann::json::array();
  for (int i = 0; i < 3; ++i) {
    lin.push_back({g.map.linear(i, 0), g.map.linear(i, 1), g.map.linear(i, 2)});
  }
  j["affine"] = {
      {"linear", lin},
      {"translation", {g.map.translation[0], g.map.translation[1], g.map.translation[2]}}};
  return j;
}

}  // namespace femesh

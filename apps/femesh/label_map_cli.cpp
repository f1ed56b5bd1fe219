// Label maps on the command line; see label_map_cli.hpp.
#include "label_map_cli.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <optional>
#include <set>

#include "femesh/core/error.hpp"
#include "femesh/io/write_by_extension.hpp"
#include "femesh/io/write_surface_stl.hpp"
#include "femesh/mesh/result_json.hpp"
#include "femesh/model/add_part.hpp"
#include "femesh/project/meshing_option_table.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "mesh_outputs.hpp"

namespace femesh::cli {
namespace {

nlohmann::json vec_json(const Vec3& v) { return {v[0], v[1], v[2]}; }

nlohmann::json to_json(const LabelSurfaceReport& r) {
  return {{"label", r.label},
          {"label_voxels", r.label_voxels},
          {"components", r.num_components},
          {"dropped_voxels", r.dropped_voxels},
          {"filled_voxels", r.filled_voxels},
          {"mask_voxels", r.mask_voxels},
          {"mask_volume", r.mask_volume},
          {"voxel_faces", r.num_faces},
          {"split_vertices", r.split_vertices},
          {"split_edges", r.split_edges},
          {"surface_volume", r.surface_volume}};
}

std::vector<std::string> extraction_warnings(const LabelSurfaceReport& r) {
  std::vector<std::string> w;
  if (r.dropped_voxels > 0) {
    w.push_back(fmt::format(
        "label {}: {} voxels in {} smaller disconnected pieces dropped (the largest of {} "
        "6-connected components is meshed)",
        r.label, r.dropped_voxels, r.num_components - 1, r.num_components));
  }
  if (r.filled_voxels > 0) {
    w.push_back(fmt::format("label {}: {} enclosed background voxels (cavities) filled", r.label,
                            r.filled_voxels));
  }
  return w;
}

struct MeshedLabel {
  LabelSurface extracted;
  std::optional<ClosestPointIndex> index;  // for quadratic mid-edge nodes
  std::optional<SurfaceConstraint> constraint;
  MeshSurfaceResult result;
};

// Several labels: one model, a part per label, every output from it.
void write_label_model(const LabelMeshJob& job, const std::vector<MeshedLabel>& meshed) {
  FeModel model;
  model.heading = "femesh mesh of " + job.file;
  for (size_t l = 0; l < meshed.size(); ++l) {
    add_part(model, meshed[l].result.mesh,
             {.name = "label_" + std::to_string(job.labels[l]),
              .element_type = job.element_type,
              .surface = meshed[l].constraint ? &*meshed[l].constraint : nullptr});
  }
  for (const std::string& p : job.outputs) write_model_by_extension(p, model);
}

}  // namespace

bool looks_like_label_map(const CtImage& image) {
  std::set<float> seen;
  float previous = -1;  // labels come in runs: look up only where the value changes
  for (float v : image.values) {
    if (v == previous) continue;
    if (v < 0 || v != std::nearbyint(v)) return false;
    if (seen.insert(v).second && seen.size() > 1000) return false;
    previous = v;
  }
  return true;
}

nlohmann::json labels_json(const LabelMapSummary& summary) {
  nlohmann::json out = nlohmann::json::array();
  for (const LabelStatistics& l : summary.labels) {
    out.push_back({{"label", l.label},
                   {"voxels", l.num_voxels},
                   {"volume", l.volume},
                   {"bounds", {vec_json(l.bounds.min), vec_json(l.bounds.max)}}});
  }
  return out;
}

std::string label_table(const LabelMapSummary& summary) {
  std::string out = fmt::format("labels       {} (and {} background voxels, label 0)\n",
                                summary.labels.size(), summary.background_voxels);
  out += fmt::format("  {:>8} {:>12} {:>14}  {}\n", "label", "voxels", "volume mm3",
                     "LPS bounds mm (min .. max)");
  for (const LabelStatistics& l : summary.labels) {
    out += fmt::format(
        "  {:>8} {:>12} {:>14.6g}  [{:.6g}, {:.6g}, {:.6g}] .. [{:.6g}, {:.6g}, {:.6g}]\n", l.label,
        l.num_voxels, l.volume, l.bounds.min[0], l.bounds.min[1], l.bounds.min[2], l.bounds.max[0],
        l.bounds.max[1], l.bounds.max[2]);
  }
  return out;
}

Index run_label_mesh(const LabelMeshJob& job, const MeshSurfaceOptions& options, PhaseLog& log,
                     const CommonFlags& flags) {
  if (job.labels.empty()) {
    throw InputError(job.file,
                     "a label map needs --label N (the label to mesh; repeatable); "
                     "`femesh info " +
                         job.file + "` lists its labels");
  }
  if (job.surface.smoothing_iterations < 0) {
    throw InputError("--label-smooth", "must be >= 0 iterations");
  }
  if (job.labels.size() > 1 && !job.skins.empty()) {
    throw InputError("--skin", "writes the exterior of one label; give one --label");
  }
  std::set<std::int32_t> unique(job.labels.begin(), job.labels.end());
  if (unique.size() != job.labels.size()) throw InputError("--label", "a label is given twice");

  const ImageReadResult read = log.run("read label map", [&] { return read_label_map(job.file); });
  const LabelMapSummary summary = label_statistics(read.image);
  for (std::int32_t label : job.labels) find_label(summary, label, job.file);

  const bool quadratic = nodes_per_element(job.element_type) == 20;
  std::vector<MeshedLabel> meshed(job.labels.size());
  for (size_t l = 0; l < job.labels.size(); ++l) {
    const std::int32_t label = job.labels[l];
    MeshedLabel& m = meshed[l];
    m.extracted = log.run(fmt::format("label {} surface", label),
                          [&] { return extract_label_surface(read.image, label, job.surface); });
    print_warnings(extraction_warnings(m.extracted.report));
    m.result = mesh_surface(m.extracted.surface, options, log);
    std::vector<std::string> warnings;
    for (const std::string& w : m.result.warnings)
      warnings.push_back(fmt::format("label {}: {}", label, w));
    print_warnings(warnings);
    if (quadratic) {
      m.index.emplace(m.extracted.surface);
      m.constraint.emplace(SurfaceConstraint{m.extracted.surface, *m.index});
    }
  }

  log.run("write", [&] {
    if (meshed.size() == 1) {
      const MeshedLabel& m = meshed.front();
      write_mesh_outputs(
          job.outputs, m.result.mesh, m.result.quality,
          {.heading = fmt::format("femesh mesh of {} label {}", job.file, job.labels.front()),
           .element_type = job.element_type,
           .surface = m.constraint ? &*m.constraint : nullptr,
           .skins = job.skins,
           .skin_triangles = job.skin_triangles});
    } else {
      write_label_model(job, meshed);
    }
  });

  Index num_invalid = 0;
  for (const MeshedLabel& m : meshed) num_invalid += m.result.summary.num_invalid;
  if (flags.json) {
    nlohmann::json parts = nlohmann::json::array();
    for (size_t l = 0; l < meshed.size(); ++l) {
      nlohmann::json p = result_json(meshed[l].result);
      p["label"] = job.labels[l];
      p["name"] = "label_" + std::to_string(job.labels[l]);
      p["extraction"] = to_json(meshed[l].extracted.report);
      parts.push_back(std::move(p));
    }
    // One label: the same keys as `femesh mesh SURFACE`, and "parts".
    nlohmann::json j = meshed.size() == 1 ? parts.front() : nlohmann::json::object();
    j["command"] = "mesh";
    j["label_map"] = {{"file", job.file},
                      {"format", read.format},
                      {"dims", read.image.dims},
                      {"spacing", vec_json(read.image.spacing)},
                      {"labels", labels_json(summary)}};
    j["parts"] = std::move(parts);
    j["options"] = meshing_options_json(options, kAllScopes);
    j["outputs"] = job.outputs;
    j["phases"] = phases_json(log);
    std::cout << j.dump(2) << "\n";
    return num_invalid;
  }
  for (size_t l = 0; l < meshed.size(); ++l) {
    const LabelSurfaceReport& e = meshed[l].extracted.report;
    const MeshSurfaceResult& r = meshed[l].result;
    fmt::print("{} label {}: {} voxels ({:.6g} mm3) -> surface of {} triangles ({:.6g} mm3)\n",
               job.file, e.label, e.mask_voxels, e.mask_volume,
               meshed[l].extracted.surface.num_triangles(), e.surface_volume);
    fmt::print(
        "  part label_{}: {} nodes, {} hexes ({}x{}x{}), mesh volume {:.6g} mm3 ({:.4f} of "
        "the surface's)\n",
        e.label, r.mesh.num_nodes(), r.mesh.num_hexes(), r.divisions[0], r.divisions[1],
        r.divisions[2], r.fit.volume, r.fit.volume_ratio);
    fmt::print("{}", optimize_line(r.optimize));
    fmt::print("{}", boundary_layer_line(r.layer));
    fmt::print("{}", quality_table(r.summary));
  }
  fmt::print("{:.2f} s\n", log.total_seconds());
  for (const std::string& o : job.outputs) fmt::print("wrote {}\n", o);
  return num_invalid;
}

std::string label_surface_path_for_project(const std::string& label_map, std::int32_t label,
                                           const std::string& project) {
  std::string stem = std::filesystem::path(label_map).filename().string();
  stem = stem.substr(0, stem.find('.'));
  return (std::filesystem::path(project).parent_path() /
          fmt::format("{}_label_{}.stl", stem, label))
      .string();
}

std::string write_label_surface_for_project(const std::string& label_map,
                                            const std::vector<std::int32_t>& labels,
                                            const LabelSurfaceOptions& options,
                                            const std::string& project, bool force) {
  if (labels.size() != 1) {
    throw InputError("--label", "a project part takes one label of " + label_map +
                                    " (add the others as parts of their own)");
  }
  if (options.smoothing_iterations < 0) {
    throw InputError("--label-smooth", "must be >= 0 iterations");
  }
  const ImageReadResult read = read_label_map(label_map);
  find_label(label_statistics(read.image), labels.front(), label_map);
  const LabelSurface extracted = extract_label_surface(read.image, labels.front(), options);
  print_warnings(extraction_warnings(extracted.report));
  const std::filesystem::path out =
      label_surface_path_for_project(label_map, labels.front(), project);
  if (!force && std::filesystem::exists(out)) {
    throw InputError(out.string(),
                     "exists (the label's surface for the project); use --force "
                     "to overwrite it");
  }
  write_surface_stl(out, extracted.surface);
  return out.string();
}

}  // namespace femesh::cli

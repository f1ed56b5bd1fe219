// femesh mesh SURFACE -o OUT... : the main job.
#include <fmt/format.h>

#include <cmath>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/core/error.hpp"
#include "femesh/image/read_image.hpp"
#include "femesh/io/write_by_extension.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/mesh/result_json.hpp"
#include "femesh/project/project_json.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/read_surface.hpp"
#include "label_map_cli.hpp"
#include "mesh_outputs.hpp"
#include "meshing_flags.hpp"
#include "output_checks.hpp"

namespace femesh::cli {
namespace {

struct MeshArgs {
  std::string surface;
  std::vector<std::string> outputs;
  double scale = 1.0;
  MeshingFlags meshing;  // every row of the options table
  std::string element_type = "C3D8";
  std::vector<std::string> skins;
  bool skin_triangles = false;
  std::vector<std::int32_t> labels;  // of a label map
  int label_smooth = LabelSurfaceOptions{}.smoothing_iterations;
  bool allow_invalid = false;
  CommonFlags flags;
};

void run_mesh(const MeshArgs& a) {
  std::vector<NamedFile> outputs = named_files(a.outputs, "-o");
  for (NamedFile& f : named_files(a.skins, "--skin")) outputs.push_back(std::move(f));
  check_outputs_apart({{a.surface, "the surface"}}, outputs);
  check_mesh_outputs(a.outputs, a.skins);
  const std::optional<ElementType> element_type = element_type_from_name(a.element_type);
  if (!element_type) {
    throw InputError("--element-type", "unknown type \"" + a.element_type +
                                           "\"; valid: C3D8, C3D8R, C3D8I, C3D20, C3D20R");
  }
  MeshSurfaceOptions options;
  options.method = MeshMethod::automatic;  // femesh mesh's default (docs/grid_method.md)
  apply_meshing_options(a.meshing.given(), options, kAllScopes, "");
  PhaseLog log = make_phase_log(a.flags);
  if (is_image_path(a.surface)) {  // a label map: label_map_cli.hpp
    if (a.scale != 1.0) throw InputError("--scale", "a label map is in mm by its geometry");
    LabelMeshJob job{.file = a.surface,
                     .labels = a.labels,
                     .outputs = a.outputs,
                     .skins = a.skins,
                     .skin_triangles = a.skin_triangles,
                     .element_type = *element_type};
    job.surface.smoothing_iterations = a.label_smooth;
    const Index num_invalid = run_label_mesh(job, options, log, a.flags);
    if (num_invalid > 0 && !a.allow_invalid) {
      throw UnacceptableMesh(fmt::format(
          "{}: {} invalid hexes; the mesh was written for inspection (--allow-invalid accepts it)",
          a.surface, num_invalid));
    }
    return;
  }
  if (!a.labels.empty())
    throw InputError("--label", "needs a label map (.nii, .nii.gz, .mha, .mhd, .nrrd)");
  const LoadedSurface loaded =
      log.run("read surface", [&] { return read_surface(a.surface, {.scale = a.scale}); });

  const MeshSurfaceResult r = mesh_surface(loaded.surface, options, log);
  print_warnings(r.warnings);
  log.run("write", [&] {
    // Quadratic elements put their boundary mid-edge nodes on the surface.
    const bool quadratic = nodes_per_element(*element_type) == 20;
    std::optional<ClosestPointIndex> index;
    std::optional<SurfaceConstraint> surface;
    if (quadratic) {
      index.emplace(loaded.surface);
      surface.emplace(SurfaceConstraint{loaded.surface, *index});
    }
    write_mesh_outputs(a.outputs, r.mesh, r.quality,
                       {.heading = "femesh mesh of " + a.surface,
                        .element_type = *element_type,
                        .surface = surface ? &*surface : nullptr,
                        .skins = a.skins,
                        .skin_triangles = a.skin_triangles});
  });

  if (a.flags.json) {
    nlohmann::json j = result_json(r);
    j["command"] = "mesh";
    j["surface"]["file"] = a.surface;
    j["surface"]["scale"] = a.scale;
    j["surface"]["clean"] = clean_json(loaded.clean);
    j["options"] = meshing_options_json(options, kAllScopes);
    j["outputs"] = a.outputs;
    j["phases"] = phases_json(log);
    j["stages"] = stages_json(log);
    std::cout << j.dump(2) << "\n";
  } else {
    const bool grid = r.method == MeshMethod::grid;
    fmt::print("{}: {} nodes, {} hexes ({}x{}x{}, {} along {}), {:.2f} s\n", a.surface,
               r.mesh.num_nodes(), r.mesh.num_hexes(), r.divisions[0], r.divisions[1],
               r.divisions[2], grid ? "overlay grid" : "block",
               r.block.alignment == BlockAlignment::principal ? "the principal axes" : "x, y, z",
               log.total_seconds());
    fmt::print("method: {} ({})\n", mesh_method_name(r.method), r.method_reason);
    if (r.grid) {
      fmt::print(
          "grid: element size {:.4g} ({}); {} cells inside, {} added for a manifold "
          "boundary\n",
          r.grid->element_size, r.grid->size_reason, r.grid->cells_inside, r.grid->repair.added);
      if (const double thin = r.grid->thinness.thinnest(); thin > 0) {
        const Vec3 at = r.grid->thinness.thinnest_at();
        fmt::print(
            "thinnest part: {:.3g} across at ({:.4g}, {:.4g}, {:.4g}), {:.2g} elements ({})\n",
            thin, at[0], at[1], at[2], r.grid->elements_across_thinnest(),
            r.grid->thin_part_resolved() ? "resolved" : "NOT resolved: under 2");
      }
    }
    fmt::print("topology: Euler characteristic of the surface {}, of the mesh boundary {} ({})\n",
               r.topology.surface_euler, r.topology.boundary_euler,
               r.topology.kept() ? "kept" : "NOT kept");
    fmt::print(
        "fidelity: surface to mesh max {:.4g} (mean {:.3g}), mesh to surface max {:.4g} "
        "(mean {:.3g}); worst {:.2f} % of the diagonal; volume {:.4f} of the surface's\n",
        r.fidelity.surface_to_mesh_max, r.fidelity.surface_to_mesh_mean,
        r.fidelity.mesh_to_surface_max, r.fidelity.mesh_to_surface_mean,
        100 * r.fidelity.worst_relative(), r.fit.volume_ratio);
    fmt::print("{}", optimize_line(r.optimize));
    fmt::print("{}", boundary_layer_line(r.layer));
    fmt::print("{}", fallback_line(r.fallback));
    fmt::print("{}", interior_fallback_line(r.interior_fallback));
    fmt::print("{}", quality_table(r.summary));
    fmt::print("{}", stages_line(log));
    for (const std::string& o : a.outputs) fmt::print("wrote {}\n", o);
  }
  if (!r.acceptable() && !a.allow_invalid) {
    throw UnacceptableMesh(
        r.summary.num_invalid > 0
            ? fmt::format("the mesh was written, but {} of its {} elements are invalid",
                          r.summary.num_invalid, r.summary.num_hexes)
            : "the mesh was written, but it did not keep the surface's topology");
  }
}

}  // namespace

void register_mesh(CLI::App& app) {
  auto args = std::make_shared<MeshArgs>();
  CLI::App* cmd = app.add_subcommand("mesh", "Mesh a closed triangle surface with hexahedra");
  cmd->add_option("SURFACE", args->surface,
                  "Surface file: .stl .obj .ply .vtk .vtp; or a label map (.nii .nii.gz .mha "
                  ".mhd .nrrd .nhdr) with --label")
      ->required();
  cmd->add_option("--label", args->labels,
                  "Of a label map: mesh the surface of this label (repeatable: one part per "
                  "label; `femesh info LABELS` lists them)")
      ->type_name("N");
  cmd->add_option("--label-smooth", args->label_smooth,
                  "Of a label map: windowed-sinc smoothing iterations of the label's voxel "
                  "surface (0: the voxel staircase)")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->outputs,
                  "Output mesh, by extension: " + output_extensions() +
                      " (Abaqus / CalculiX, VTK, FEBio, Gmsh); repeatable")
      ->required();
  cmd->add_option("--scale", args->scale, "Multiply coordinates by S (1000: metres to mm)");
  add_meshing_flags(*cmd, args->meshing, kAllScopes);
  cmd->add_option("--element-type", args->element_type,
                  "Element type of .inp, .feb, .msh and .vtu outputs: C3D8, C3D8R, C3D8I, or "
                  "quadratic C3D20, C3D20R (mid-edge nodes of the boundary on the surface)")
      ->capture_default_str();
  cmd->add_option("--skin", args->skins,
                  "Also write the exterior as a surface mesh: .inp (S4 shells), .stl, .vtp")
      ->type_name("FILE");
  cmd->add_flag("--skin-triangles", args->skin_triangles,
                "The exterior as triangles (S3 in .inp), each quad split along its shorter "
                "diagonal");
  cmd->add_flag("--allow-invalid", args->allow_invalid,
                "Exit 0 even if elements are invalid or the topology was lost (default: exit "
                "status 4 once the mesh is written; docs/cli.md)");
  add_common_flags(*cmd, args->flags);
  cmd->footer(
      "Without --divisions or --element-size, the element size gives about 8000 hexes\n"
      "(before the boundary layer, which adds one hex per boundary quad); the grid's\n"
      "gives about 8000 cells inside the surface, its thinnest part 2 across.\n"
      "--method auto (the default) takes the block where its mesh is valid, keeps the\n"
      "topology and lies within 1 % of the diagonal, else the overlay grid.\n"
      "Exit status 4: the mesh was written but has invalid elements or lost the topology.\n"
      "Example: femesh mesh bone.vtp --scale 1000 --element-size 1 -o bone.inp -o bone.vtu");
  cmd->callback([args] { run_mesh(*args); });
}

}  // namespace femesh::cli

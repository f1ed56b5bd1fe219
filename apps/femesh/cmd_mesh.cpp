// femesh mesh SURFACE -o OUT... : the main job.
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <optional>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/core/error.hpp"
#include "femesh/project/project_json.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/mesh/result_json.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/read_surface.hpp"
#include "mesh_outputs.hpp"
#include "option_values.hpp"
#include "output_checks.hpp"

namespace femesh::cli {
namespace {

struct MeshArgs {
  std::string surface;
  std::vector<std::string> outputs;
  double scale = 1.0;
  std::string divisions;
  std::optional<double> element_size;  // none: from the default count
  AlignmentFlags alignment;
  double padding = 0;
  int smooth = SmoothOptions{}.iterations;
  int interior_smooth = MultiblockMeshOptions{}.interior.max_iterations;
  bool untangle = true;
  bool optimize = true;
  bool restore_validity = MeshingOptions{}.restore_validity;
  bool fallback = true;
  bool boundary_layer = MeshingOptions{}.boundary_layer;
  std::string element_type = "C3D8";
  std::vector<std::string> skins;
  bool skin_triangles = false;
  std::string interior = interior_method_name(MultiblockMeshOptions{}.interior_method);
  std::string projection = "closest";
  int guarded = 0;
  bool ogrid = false;
  double ogrid_core = OGrid{}.core;
  std::string ogrid_axis;
  std::int64_t max_elements = SeedOptions{}.max_hexes;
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
  PhaseLog log = make_phase_log(a.flags);
  const LoadedSurface loaded =
      log.run("read surface", [&] { return read_surface(a.surface, {.scale = a.scale}); });

  MeshSurfaceOptions options;
  options.block = {.alignment = a.alignment.value(), .padding = a.padding};
  options.seeds.max_hexes = a.max_elements;
  if (!a.divisions.empty()) options.seeds.divisions = parse_divisions(a.divisions);
  options.seeds.element_size = a.element_size;  // 0 is refused there, not ignored
  options.meshing.mesh.smooth.iterations = a.smooth;
  options.meshing.mesh.interior.max_iterations = a.interior_smooth;
  const std::optional<InteriorMethod> interior = interior_method_from_name(a.interior);
  if (!interior) {
    throw InputError("--interior", "unknown method \"" + a.interior +
                                       "\"; valid: harmonic, elliptic, transfinite");
  }
  options.meshing.mesh.interior_method = *interior;
  if (a.projection == "lines") {
    options.meshing.mesh.projection = Projection::along_grid_lines;
  } else if (a.projection == "closest") {
    options.meshing.mesh.projection = Projection::closest_point;
  } else {
    throw InputError("--projection",
                     "unknown method \"" + a.projection + "\"; valid: closest, lines");
  }
  if (!a.untangle) options.meshing.untangle.max_sweeps = 0;
  options.meshing.optimize = a.optimize;
  options.meshing.restore_validity = a.restore_validity;
  if (!a.fallback) {
    options.meshing.fallback_surface_quads.sweeps = 0;
    options.meshing.fallback_interior = false;
  }
  options.meshing.boundary_layer = a.boundary_layer;
  if (a.guarded < 0) throw InputError("--guarded-smooth", "must be >= 0 sweeps");
  options.meshing.guarded.sweeps = a.guarded;
  if (a.ogrid) {
    OGrid o;
    o.core = a.ogrid_core;
    if (!a.ogrid_axis.empty()) o.axis = parse_axis(a.ogrid_axis, "--ogrid-axis");
    options.ogrid = o;
  }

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
    j["outputs"] = a.outputs;
    j["phases"] = phases_json(log);
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print("{}: {} nodes, {} hexes ({}x{}x{}, block along {}), {:.2f} s\n", a.surface,
               r.mesh.num_nodes(), r.mesh.num_hexes(), r.divisions[0], r.divisions[1],
               r.divisions[2],
               r.block.alignment == BlockAlignment::principal ? "the principal axes" : "x, y, z",
               log.total_seconds());
    fmt::print("{}", optimize_line(r.optimize));
    fmt::print("{}", boundary_layer_line(r.layer));
    fmt::print("{}", fallback_line(r.fallback));
    fmt::print("{}", interior_fallback_line(r.interior_fallback));
    fmt::print("{}", quality_table(r.summary));
    for (const std::string& o : a.outputs) fmt::print("wrote {}\n", o);
  }
}

}  // namespace

void register_mesh(CLI::App& app) {
  auto args = std::make_shared<MeshArgs>();
  CLI::App* cmd = app.add_subcommand("mesh", "Mesh a closed triangle surface with hexahedra");
  cmd->add_option("SURFACE", args->surface, "Surface file: .stl .obj .ply .vtk .vtp")->required();
  cmd->add_option("-o,--output", args->outputs,
                  "Output mesh, by extension: .inp (Abaqus) or .vtu; repeatable")
      ->required();
  cmd->add_option("--scale", args->scale, "Multiply coordinates by S (1000: metres to mm)");
  cmd->add_option("--divisions", args->divisions, "Elements per block axis: N or I,J,K");
  cmd->add_option("--element-size", args->element_size,
                  "Target element size H: each axis gets ceil(length / H) elements")
      ->excludes("--divisions");
  add_alignment_flags(*cmd, args->alignment);
  cmd->add_option("--padding", args->padding, "Grow the block by P on every side (surface units)");
  cmd->add_option("--smooth", args->smooth,
                  "At most N smoothing sweeps of the surface nodes (0: projection only)")
      ->capture_default_str();
  cmd->add_option("--interior-smooth", args->interior_smooth,
                  "At most N iterations of the interior's harmonic solve (0: transfinite only)")
      ->capture_default_str();
  cmd->add_option("--interior", args->interior,
                  "Interior nodes: harmonic (converged Laplacian), elliptic (then Winslow), or "
                  "transfinite (as interpolated)")
      ->capture_default_str();
  cmd->add_option("--projection", args->projection,
                  "How the block's outer nodes first reach the surface: closest (point), or "
                  "lines (along the grid lines: an O-grid's radial lines from the core)")
      ->capture_default_str();
  cmd->add_option("--guarded-smooth", args->guarded,
                  "Sweeps of quality-guarded smoothing of the finished mesh (a move is kept only "
                  "if it does not lower the local minimum scaled Jacobian)")
      ->capture_default_str();
  cmd->add_flag(
      "--untangle,!--no-untangle", args->untangle,
      "Repair folded hexes by moving their nodes (default on; surface nodes stay on the surface)");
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
  cmd->add_flag("--optimize,!--no-optimize", args->optimize,
                "Untangle, then improve the worst hexes, by a barrier energy minimised over whole "
                "regions (default on; feature edges stay unless a hex needs them to move)");
  cmd->add_flag("--boundary-layer,--pillow,!--no-boundary-layer,!--no-pillow", args->boundary_layer,
                "Once optimized, insert one layer of hexes along the whole surface (pillowing), so "
                "that no hex has two faces on it, and untangle and optimize again (default on)");
  cmd->add_flag("--restore-validity,!--no-restore-validity", args->restore_validity,
                "If hexes are still invalid, let their boundary nodes leave the surface as "
                "little as makes them valid (default off; a warning says how far)");
  cmd->add_flag("--fallback,!--no-fallback", args->fallback,
                "If hexes are still invalid, mesh once more with the surface quads' worst angles "
                "opened first, and keep that if every hex is valid; then, if hexes are still "
                "invalid or the worst is below scaled Jacobian 0.1, once more with the other "
                "interior (harmonic / elliptic), kept if better (default on; each costs one more "
                "build, only where it runs)");
  CLI::Option* ogrid = cmd->add_flag(
      "--ogrid", args->ogrid,
      "Mesh an O-grid of the block: a core and a layer of 6 blocks, so no block edge lies on "
      "the surface");
  cmd->add_option("--ogrid-core", args->ogrid_core, "Core size as a fraction of the block, (0, 1)")
      ->needs(ogrid)
      ->capture_default_str();
  cmd->add_option("--ogrid-axis", args->ogrid_axis,
                  "Leave the faces normal to block axis u, v or w open (a 5-block butterfly)")
      ->needs(ogrid);
  cmd->add_option("--max-elements", args->max_elements, "Refuse meshes with more hexes than this")
      ->transform(element_count_validator())
      ->capture_default_str();
  add_common_flags(*cmd, args->flags);
  cmd->footer(
      "Without --divisions or --element-size, the element size gives about 8000 hexes\n"
      "(before the boundary layer, which adds one hex per boundary quad).\n"
      "Example: femesh mesh bone.vtp --scale 1000 --element-size 1 -o bone.inp -o bone.vtu");
  cmd->callback([args] { run_mesh(*args); });
}

}  // namespace femesh::cli

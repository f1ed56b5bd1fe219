// femesh project new|edit|show|build : a project file (NAME.femesh.json) of a
// block structure, edited step by step with undo/redo, then meshed.
#include <fmt/format.h>
#include <fmt/ranges.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <sstream>

#include "cli_common.hpp"
#include "cmd_project_materials.hpp"
#include "cmd_project_model.hpp"
#include "cmd_project_refit.hpp"
#include "commands.hpp"
#include "femesh/blocks/blocks_json.hpp"
#include "femesh/blocks/check_block_structure.hpp"
#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/error.hpp"
#include "femesh/image/read_image.hpp"
#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/result_json.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/project/project_description.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "label_map_cli.hpp"
#include "mesh_outputs.hpp"
#include "output_checks.hpp"
#include "meshing_flags.hpp"
#include "option_values.hpp"

namespace femesh::cli {
namespace {

namespace fs = std::filesystem;

// ---- project new -----------------------------------------------------------

struct NewArgs {
  std::string surface;
  std::string blocks;
  std::string output;
  double scale = 1.0;
  MeshingFlags meshing;  // the options table's rows but the O-grid's
  bool force = false;
  std::vector<std::int32_t> labels;  // of a label map
  int label_smooth = LabelSurfaceOptions{}.smoothing_iterations;
  CommonFlags flags;
};

void run_new(const NewArgs& args) {
  check_outputs_apart({{args.surface, "the surface"}, {args.blocks, "--blocks"}},
                      {{args.output, "-o"}});
  if (!args.force && fs::exists(args.output)) {
    throw InputError(args.output, "exists; use --force to overwrite it");
  }
  NewArgs a = args;
  if (!a.surface.empty() && is_image_path(a.surface)) {  // a label map: label_map_cli.hpp
    if (a.scale != 1.0) throw InputError("--scale", "a label map is in mm by its geometry");
    a.surface = write_label_surface_for_project(
        a.surface, a.labels, {.smoothing_iterations = a.label_smooth}, a.output, a.force);
  } else if (!a.labels.empty()) {
    throw InputError("--label", "needs a label map (.nii, .nii.gz, .mha, .mhd, .nrrd)");
  }
  // Block rows shape the new block; meshing rows are stored in the project.
  const MeshSurfaceOptions options = a.meshing.options();
  const nlohmann::json meshing_values = a.meshing.given(OptionScope::meshing);
  if (!a.blocks.empty()) {
    const nlohmann::json block_values = a.meshing.given(OptionScope::block);
    for (const auto& [key, v] : block_values.items()) {
      if (key != "max_elements") {
        throw InputError(meshing_option_flag(*find_meshing_option(key)),
                         "shapes a fitted block; --blocks brings its own");
      }
    }
  }
  ProjectFile p;
  if (!a.blocks.empty()) {
    std::optional<fs::path> surface;
    if (!a.surface.empty()) surface = a.surface;
    p = new_project_from_blocks(a.blocks, surface, a.scale);
  } else {
    if (a.surface.empty()) throw InputError("project new", "give a SURFACE or --blocks FILE.vtk");
    p = new_project_from_surface(a.surface, a.scale, options.block, options.seeds);
  }
  if (!meshing_values.empty()) p.meshing = meshing_values;
  const bool grid = options.method == MeshMethod::grid;
  if (grid) {
    // No blocks to edit: the part is meshed by the overlay grid of its surface.
    if (!a.blocks.empty()) throw InputError("--method grid", "meshes a surface, not --blocks");
    p.history = History(BlockStructure{});
    if (options.seeds.element_size && !p.meshing.contains("grid_element_size"))
      p.meshing["grid_element_size"] = *options.seeds.element_size;
  } else if (options.method != MeshMethod::block && options.method != MeshMethod::automatic) {
    throw InputError("--method", "a project's part takes block or grid");
  }
  if (options.method == MeshMethod::automatic) p.meshing.erase("method");
  if (p.surface) {
    p.name = part_name_for_surface(*p.surface);
    p.surface = path_for_project(*p.surface, a.output);
  }
  write_project(a.output, p);
  const BlockStructure& s = p.blocks();
  if (a.flags.json) {
    nlohmann::json j;
    j["command"] = "project new";
    j["project"] = a.output;
    j["surface"] = p.surface ? nlohmann::json(*p.surface) : nlohmann::json(nullptr);
    j["blocks"] = s.num_blocks();
    j["vertices"] = s.num_vertices();
    j["hexes"] = num_hexes(s);
    j["method"] = grid ? "grid" : "block";
    std::cout << j.dump(2) << "\n";
  } else if (grid) {
    fmt::print("wrote {}: no blocks, the part is meshed by the overlay grid of its surface\n",
               a.output);
  } else {
    fmt::print("wrote {}: {} blocks, {} vertices, {} hexes\n", a.output, s.num_blocks(),
               s.num_vertices(), num_hexes(s));
  }
}

// ---- project edit ----------------------------------------------------------

struct EditArgs {
  std::string project;
  std::string part;  // empty: the first part
  std::string gesture;
  CommonFlags flags;
  // Set by the verb's callback; the edit command's callback applies it.
  std::optional<Edit> edit;
  std::string history_move;  // "undo" or "redo"
  std::vector<std::string> extras;

  // Verb arguments (each verb uses a few).
  std::int32_t vertex = -1, vertex_b = -1, block = -1;
  int side = -1;
  std::string by, to, axis, edge, blocks, plane, point, normal;
  double offset = 0, t = 0.5, distance = 0, tolerance = 0, size = 0, ratio = 1, core = 0.5;
  Index count = 0, layer = 0;
  bool all = false;
  std::string json;
};

ChainTarget chain_target(const EditArgs& a) {
  const int given = (!a.edge.empty()) + (a.block >= 0) + a.all;
  if (given != 1) throw InputError("target", "give exactly one of --edge A,B, --block B, --all");
  if (!a.edge.empty()) return EdgeChainRef{parse_edge(a.edge, "--edge")};
  if (a.block >= 0) {
    if (a.axis.empty()) throw InputError("--block", "needs --axis u|v|w");
    return BlockAxisChainRef{BlockId{a.block}, parse_axis(a.axis, "--axis")};
  }
  return AllChains{};
}

void run_edit(const EditArgs& a) {
  if (!a.edit && a.history_move.empty()) {
    const std::string valid =
        "move-vertex, move-edge, move-face, lock, unlock, split, extrude, delete, mirror, "
        "divisions, grading, json, undo, redo";
    if (a.extras.empty()) throw InputError("project edit", "needs a verb; valid: " + valid);
    throw InputError(a.extras.front(), "unknown edit verb; valid: " + valid);
  }
  ProjectFile p = read_project(a.project);
  Index part_index = 0;
  if (!a.part.empty()) {
    part_index = p.find_part(a.part);
    if (part_index < 0) {
      throw InputError("--part", "no part \"" + a.part + "\" in " + a.project + "; parts: " +
                                     fmt::format("{}", fmt::join(p.part_names(), ", ")));
    }
  }
  History& history = p.part(part_index).history;
  std::string what;
  if (a.edit) {
    history.apply(*a.edit, a.gesture);
    what = edit_type_name(*a.edit);
  } else if (a.history_move == "undo") {
    history.undo();
    what = "undo";
  } else {
    history.redo();
    what = "redo";
  }
  write_project(a.project, p);  // only after the edit succeeded
  const BlockStructure& s = history.current();
  const std::vector<Diagnostic> ds = check_block_structure(s);
  if (a.flags.json) {
    nlohmann::json j;
    j["command"] = "project edit";
    j["project"] = a.project;
    j["part"] = p.part(part_index).name;
    j["action"] = what;
    if (a.edit) j["edit"] = to_json(*a.edit);
    j["cursor"] = history.cursor();
    j["num_states"] = history.states().size();
    j["blocks"] = s.num_blocks();
    j["vertices"] = s.num_vertices();
    j["hexes"] = num_hexes(s);
    j["diagnostics"] = to_json(ds);
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print("{}: {} (step {} of {}): {} blocks, {} vertices, {} hexes\n", a.project, what,
               history.cursor(), history.states().size() - 1, s.num_blocks(), s.num_vertices(),
               num_hexes(s));
    for (const Diagnostic& d : ds) {
      fmt::print("{}: {}: {}\n", d.severity == Severity::error ? "error" : "warning", d.item,
                 d.message);
    }
  }
}

// Registers one verb: its callback turns the parsed arguments into an edit.
CLI::App* add_verb(CLI::App& edit, const std::shared_ptr<EditArgs>& args, const std::string& name,
                   const std::string& description, std::function<Edit(const EditArgs&)> make) {
  CLI::App* v = edit.add_subcommand(name, description);
  add_common_flags(*v, args->flags);
  v->callback([args, make] { args->edit = make(*args); });
  return v;
}

void register_edit(CLI::App& project) {
  auto args = std::make_shared<EditArgs>();
  CLI::App* cmd = project.add_subcommand(
      "edit", "Apply one edit (or undo/redo) to a project file; a failed edit changes nothing");
  cmd->add_option("PROJECT", args->project, "Project file NAME.femesh.json")->required();
  cmd->add_option("--part", args->part, "The part whose blocks to edit (default: the first)");
  cmd->add_option("--gesture", args->gesture,
                  "Gesture id: consecutive edits with the same id undo as one step");
  add_common_flags(*cmd, args->flags);
  cmd->require_subcommand(0, 1);
  cmd->allow_extras();
  cmd->footer(
      "Ids are those `femesh project show` prints; faces are BLOCK SIDE, side 0..5 = u0 u1 v0 v1 "
      "w0 w1.\nExample: femesh project edit p.femesh.json split 0 --axis w --t 0.5");
  cmd->callback([args, cmd] {
    args->extras = cmd->remaining();
    run_edit(*args);
  });

  auto vec = [](const std::string& s, const char* o) { return parse_vec3(s, o); };

  CLI::App* v = add_verb(*cmd, args, "move-vertex", "Move a vertex by a vector or to a position",
                         [vec](const EditArgs& a) -> Edit {
                           MoveVertex e{VertexId{a.vertex}, std::nullopt, std::nullopt};
                           if (a.by.empty() == a.to.empty())
                             throw InputError("move-vertex", "give exactly one of --by, --to");
                           if (!a.by.empty()) e.by = vec(a.by, "--by");
                           if (!a.to.empty()) e.to = vec(a.to, "--to");
                           return e;
                         });
  v->add_option("ID", args->vertex, "Vertex id")->required();
  v->add_option("--by", args->by, "Displacement X,Y,Z");
  v->add_option("--to", args->to, "New position X,Y,Z");

  v = add_verb(*cmd, args, "move-edge", "Move both vertices of an edge by a vector",
               [vec](const EditArgs& a) -> Edit {
                 return MoveEdge{{VertexId{a.vertex}, VertexId{a.vertex_b}}, vec(a.by, "--by")};
               });
  v->add_option("A", args->vertex, "First vertex id")->required();
  v->add_option("B", args->vertex_b, "Second vertex id")->required();
  v->add_option("--by", args->by, "Displacement X,Y,Z")->required();

  v = add_verb(*cmd, args, "move-face", "Move the 4 vertices of a block face by a vector",
               [vec](const EditArgs& a) -> Edit {
                 return MoveFace{{BlockId{a.block}, a.side}, vec(a.by, "--by")};
               });
  v->add_option("BLOCK", args->block, "Block id")->required();
  v->add_option("SIDE", args->side, "Face 0..5: u0 u1 v0 v1 w0 w1")->required();
  v->add_option("--by", args->by, "Displacement X,Y,Z")->required();

  v = add_verb(*cmd, args, "lock", "Lock a vertex: it refuses moves",
               [](const EditArgs& a) -> Edit { return LockVertex{VertexId{a.vertex}}; });
  v->add_option("ID", args->vertex, "Vertex id")->required();
  v = add_verb(*cmd, args, "unlock", "Unlock a vertex",
               [](const EditArgs& a) -> Edit { return UnlockVertex{VertexId{a.vertex}}; });
  v->add_option("ID", args->vertex, "Vertex id")->required();

  v = add_verb(*cmd, args, "split",
               "Split a block across an axis; the split propagates so no vertex hangs",
               [](const EditArgs& a) -> Edit {
                 SplitBlock e{BlockId{a.block}, std::nullopt, std::nullopt, a.t};
                 if (a.axis.empty() == a.edge.empty())
                   throw InputError("split", "give exactly one of --axis, --edge");
                 if (!a.axis.empty()) e.axis = parse_axis(a.axis, "--axis");
                 if (!a.edge.empty()) e.edge = parse_edge(a.edge, "--edge");
                 return e;
               });
  v->add_option("BLOCK", args->block, "Block id")->required();
  v->add_option("--axis", args->axis, "Axis to divide: u, v or w");
  v->add_option("--edge", args->edge, "An edge A,B of the block to divide (t runs from A to B)");
  v->add_option("--t", args->t, "Where to split, in (0, 1)")->capture_default_str();

  v = add_verb(*cmd, args, "extrude", "Add a block on an exterior face, along its outward normal",
               [](const EditArgs& a) -> Edit {
                 return ExtrudeFace{{BlockId{a.block}, a.side}, a.distance};
               });
  v->add_option("BLOCK", args->block, "Block id")->required();
  v->add_option("SIDE", args->side, "Face 0..5: u0 u1 v0 v1 w0 w1")->required();
  v->add_option("DISTANCE", args->distance, "Extrusion distance (> 0)")->required();

  v = add_verb(*cmd, args, "delete", "Remove a block (and the vertices only it used)",
               [](const EditArgs& a) -> Edit { return DeleteBlock{BlockId{a.block}}; });
  v->add_option("BLOCK", args->block, "Block id")->required();

  v = add_verb(*cmd, args, "mirror",
               "Add the mirror image of blocks about a plane, merging vertices on it",
               [vec](const EditArgs& a) -> Edit {
                 const std::vector<BlockId> ids = parse_block_ids(a.blocks, "--blocks");
                 Mirror e;
                 if (!a.plane.empty()) {
                   if (!a.point.empty() || !a.normal.empty())
                     throw InputError("mirror", "give --plane or --point/--normal, not both");
                   e = mirror_about_coordinate_plane(ids, parse_plane(a.plane), a.offset);
                 } else {
                   if (a.point.empty() || a.normal.empty())
                     throw InputError("mirror", "give --plane x|y|z or --point and --normal");
                   e.blocks = ids;
                   e.point = vec(a.point, "--point");
                   e.normal = vec(a.normal, "--normal");
                 }
                 if (a.tolerance > 0) e.tolerance = a.tolerance;
                 return e;
               });
  v->add_option("--blocks", args->blocks, "Block ids B1,B2,... (default: all)");
  v->add_option("--plane", args->plane, "Coordinate plane x, y or z (= --offset)");
  v->add_option("--offset", args->offset, "Offset of the coordinate plane");
  v->add_option("--point", args->point, "A point X,Y,Z of the plane");
  v->add_option("--normal", args->normal, "The plane's normal X,Y,Z");
  v->add_option("--tolerance", args->tolerance, "Merge radius (default 1e-3 x mean edge)");

  v = add_verb(*cmd, args, "ogrid",
               "Replace blocks by a core and a layer of blocks around it (an O-grid)",
               [](const EditArgs& a) -> Edit {
                 OGrid e;
                 e.blocks = parse_block_ids(a.blocks, "--blocks");
                 e.core = a.core;
                 if (!a.axis.empty()) e.axis = parse_axis(a.axis, "--axis");
                 if (a.layer > 0) e.layer_divisions = a.layer;
                 return e;
               });
  v->add_option("--blocks", args->blocks, "Block ids B1,B2,... (default: all)");
  v->add_option("--core", args->core, "Core size as a fraction of the blocks, (0, 1)")
      ->capture_default_str();
  v->add_option("--axis", args->axis,
                "Leave the faces normal to this block axis (u, v, w) open: a 5-block butterfly");
  v->add_option("--layer", args->layer, "Elements across the layer (default: by element size)");

  auto add_target = [&](CLI::App* verb) {
    verb->add_option("--edge", args->edge, "The chain of edge A,B");
    verb->add_option("--block", args->block, "The chain of a block axis (with --axis)");
    verb->add_option("--axis", args->axis, "Block axis u, v or w");
    verb->add_flag("--all", args->all, "Every chain");
  };
  v = add_verb(
      *cmd, args, "divisions", "Set the divisions of edge chains", [](const EditArgs& a) -> Edit {
        SetDivisions e{chain_target(a), std::nullopt, std::nullopt};
        if ((a.count > 0) == (a.size > 0))
          throw InputError("divisions", "give exactly one of --count N (>= 1), --size H (> 0)");
        if (a.count > 0) e.count = a.count;
        if (a.size > 0) e.element_size = a.size;
        return e;
      });
  add_target(v);
  v->add_option("--count", args->count, "Elements along the chain (>= 1)");
  v->add_option("--size", args->size, "Element size H: ceil(length / H) elements");

  v = add_verb(*cmd, args, "grading", "Set the grading (first / last element length) of chains",
               [](const EditArgs& a) -> Edit {
                 return SetGrading{chain_target(a), a.ratio};
               });
  add_target(v);
  v->add_option("--ratio", args->ratio, "First / last element length (> 0)")->required();

  v = add_verb(*cmd, args, "json",
               "Apply an edit given as JSON (the schema of docs/project_file.md)",
               [](const EditArgs& a) -> Edit {
                 nlohmann::json j;
                 try {
                   j = nlohmann::json::parse(a.json);
                 } catch (const nlohmann::json::parse_error& e) {
                   throw InputError("json", std::string("not valid JSON: ") + e.what());
                 }
                 try {
                   return edit_from_json(j);
                 } catch (const InputError& e) {
                   throw InputError("json edit" + e.where(), e.reason());
                 }
               });
  v->add_option("EDIT", args->json, R"(e.g. '{"type": "split_block", "block": 0, "axis": 2}')")
      ->required();

  for (const char* name : {"undo", "redo"}) {
    CLI::App* h = cmd->add_subcommand(
        name, std::string(name) == "undo" ? "Undo the last step" : "Redo the next step");
    add_common_flags(*h, args->flags);
    h->callback([args, name] { args->history_move = name; });
  }
}

// ---- project show ----------------------------------------------------------

struct ShowArgs {
  std::string project;
  CommonFlags flags;
};

void run_show(const ShowArgs& a) {
  const ProjectFile p = read_project(a.project);
  const BlockStructure& s = p.blocks();
  const EdgeChains chains = edge_chains(s);
  const std::vector<Diagnostic> ds = check_block_structure(s);
  auto seed_of = [&](EdgeKey e) {
    const auto it = s.seeds.find(e);
    return it == s.seeds.end() ? EdgeSeed{0, 1.0} : it->second;
  };
  if (a.flags.json) {
    nlohmann::json j = {{"command", "project show"}, {"project", a.project}};
    j.update(describe_project(p));
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("{}: surface {} (scale {}), {} vertices, {} blocks, {} chains, {} hexes\n", a.project,
             p.surface ? *p.surface : "none", p.scale, s.num_vertices(), s.num_blocks(),
             chains.chains.size(), num_hexes(s));
  fmt::print("vertices:\n");
  for (VertexId id : s.vertex_ids()) {
    const Vertex& v = s.vertex(id);
    fmt::print("  {:>5}  {:>14.6g} {:>14.6g} {:>14.6g}{}\n", id.value, v.position[0], v.position[1],
               v.position[2], v.locked ? "  locked" : "");
  }
  fmt::print("blocks:\n");
  for (BlockId id : s.block_ids()) {
    std::string ids;
    for (VertexId v : s.block(id).vertices) ids += fmt::format(" {}", v.value);
    const Divisions d = block_seeds(s, id).divisions;
    fmt::print("  {:>5}  vertices{}  {}x{}x{}\n", id.value, ids, d[0], d[1], d[2]);
  }
  fmt::print("chains:\n");
  for (const EdgeChain& c : chains.chains) {
    const EdgeKey e = c.edges.front().edge;
    const EdgeSeed seed = seed_of(e);
    fmt::print("  edge {}-{}: {} divisions, grading {}, {} edges{}\n", e.a.value, e.b.value,
               seed.divisions, seed.grading, c.edges.size(),
               c.orientable ? "" : ", not orientable");
  }
  fmt::print("check: {} errors, {} warnings\n", num_errors(ds),
             static_cast<Index>(ds.size()) - num_errors(ds));
  for (const Diagnostic& d : ds) {
    fmt::print("  {}: {}: {}\n", d.severity == Severity::error ? "error" : "warning", d.item,
               d.message);
  }
  for (Index i = 0; i < p.num_parts(); ++i) {
    const nlohmann::json& m = p.part(i).materials;
    if (m.is_null()) continue;
    fmt::print("CT materials of part {}: image {}, {}\n", p.part(i).name,
               m.value("image", std::string("?")), m.value("method", std::string("gauss_hu")));
  }
  fmt::print("history: step {} of {}{}{}\n", p.history.cursor(), p.history.states().size() - 1,
             p.history.can_undo() ? ", can undo" : "", p.history.can_redo() ? ", can redo" : "");
}

// ---- project build ---------------------------------------------------------

struct BuildArgs {
  std::string project;
  std::vector<std::string> outputs;
  CommonFlags flags;
};

void run_build(const BuildArgs& a) {
  check_outputs_apart(project_inputs(a.project), named_files(a.outputs, "-o"));
  if (build_as_model(a.project, a.outputs)) {  // parts and a model: cmd_project_model.cpp
    run_model_build(a.project, a.outputs, a.flags);
    return;
  }
  check_mesh_outputs(a.outputs);
  PhaseLog log = make_phase_log(a.flags);
  const ProjectFile p = log.run("read project", [&] { return read_project(a.project); });
  const ProjectBuildResult r = build_project(p, a.project, log);
  print_warnings(r.warnings);
  const HexMesh& m = r.mesh;
  log.run("write", [&] {
    write_mesh_outputs(a.outputs, m, r.quality,
                       {.heading = "femesh project build of " + a.project});
  });
  if (a.flags.json) {
    nlohmann::json j;
    j["command"] = "project build";
    j["project"] = a.project;
    if (r.diagnosis) j["surface"] = to_json(*r.diagnosis);
    j["blocks"] = p.blocks().num_blocks();
    j["mesh"] = mesh_counts_json(m);
    j["mesh"]["exterior_block_faces"] = r.exterior_faces.size();
    j.update(meshing_json(r));
    j["outputs"] = a.outputs;
    j["phases"] = phases_json(log);
    j["stages"] = stages_json(log);
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print("{}: {} blocks, {} nodes, {} hexes, {:.2f} s\n", a.project, p.blocks().num_blocks(),
               m.num_nodes(), m.num_hexes(), log.total_seconds());
    fmt::print("{}", optimize_line(r.optimize));
    fmt::print("{}", boundary_layer_line(r.layer));
    fmt::print("{}", fallback_line(r.fallback));
    fmt::print("{}", interior_fallback_line(r.interior_fallback));
    fmt::print("{}", quality_table(r.summary));
    fmt::print("{}", stages_line(log));
    for (const std::string& o : a.outputs) fmt::print("wrote {}\n", o);
  }
}

}  // namespace

void register_project(CLI::App& app) {
  CLI::App* project =
      app.add_subcommand("project", "Project files: a block structure edited step by step");
  project->require_subcommand(1);

  auto na = std::make_shared<NewArgs>();
  CLI::App* cmd = project->add_subcommand(
      "new", "Create a project: one block around a surface, or IA-FEMesh blocks (--blocks)");
  cmd->add_option("SURFACE", na->surface,
                  "Surface file: .stl .obj .ply .vtk .vtp; or a label map (.nii .nii.gz .mha "
                  ".mhd .nrrd .nhdr) with --label: its surface is written beside the project as "
                  "NAME_label_N.stl");
  cmd->add_option("--label", na->labels, "Of a label map: the label to mesh")->type_name("N");
  cmd->add_option("--label-smooth", na->label_smooth,
                  "Of a label map: windowed-sinc smoothing iterations of the label's voxel surface")
      ->capture_default_str();
  cmd->add_option("-o,--output", na->output, "Project file to write, NAME.femesh.json")->required();
  cmd->add_option("--blocks", na->blocks, "IA-FEMesh building-block file (.vtk) to import");
  cmd->add_option("--scale", na->scale, "Multiply surface coordinates by S (1000: m to mm)");
  add_new_block_flags(*cmd, na->meshing);
  cmd->add_flag("--force", na->force, "Overwrite an existing project file");
  add_common_flags(*cmd, na->flags);
  cmd->footer(
      "Example: femesh project new bone.vtp --scale 1000 --element-size 1 -o "
      "bone.femesh.json\nThe surface path is stored relative to the project file.");
  cmd->callback([na] { run_new(*na); });

  register_edit(*project);

  auto sa = std::make_shared<ShowArgs>();
  cmd = project->add_subcommand("show",
                                "Print a project's vertices, blocks, chains, validity and history");
  cmd->add_option("PROJECT", sa->project, "Project file NAME.femesh.json")->required();
  add_common_flags(*cmd, sa->flags);
  cmd->callback([sa] { run_show(*sa); });

  auto ba = std::make_shared<BuildArgs>();
  cmd = project->add_subcommand("build", "Mesh a project's blocks (fitted to its surface, if any)");
  cmd->add_option("PROJECT", ba->project, "Project file NAME.femesh.json")->required();
  cmd->add_option("-o,--output", ba->outputs,
                  "Output, by extension: .inp (Abaqus / CalculiX), .vtu, .feb (FEBio), .msh "
                  "(Gmsh); repeatable. With a model definition or several parts, .inp is the "
                  "complete model (docs/model.md)")
      ->required();
  add_common_flags(*cmd, ba->flags);
  cmd->footer(
      "Meshing options come from the project's \"meshing\" object, whose keys are the "
      "meshing options of `femesh options` (docs/options.md).");
  cmd->callback([ba] { run_build(*ba); });

  register_project_model(*project);
  register_project_materials(*project);
  register_project_refit(*project);
}

}  // namespace femesh::cli

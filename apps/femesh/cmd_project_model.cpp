// femesh project part|nset|elset|surface|material|section|bc|load|pressure|step
// and the model side of project build. See cmd_project_model.hpp and docs/model.md.
//
// Every verb reads the project, changes a copy, checks the whole definition
// (check_model_definition) and writes the file atomically only then: a failed
// verb leaves the file byte-identical. Verbs that add a selection (nset,
// elset, surface) or a force by area mesh the part they belong to and
// evaluate its sets, so that an empty selection fails at once, naming the set
// (cost: one build of that part, seconds for a bone at 1 mm; the other parts
// are not meshed).
#include "cmd_project_model.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>

#include "femesh/blocks/block_divisions.hpp"
#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/image/read_image.hpp"
#include "femesh/io/write_by_extension.hpp"
#include "femesh/mesh/result_json.hpp"
#include "femesh/model/check_fe_model.hpp"
#include "femesh/model/check_model_definition.hpp"
#include "femesh/model/model_json.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/project/build_project_model.hpp"
#include "femesh/project/ct_cell_arrays.hpp"
#include "femesh/project/project_json.hpp"
#include "label_map_cli.hpp"
#include "meshing_flags.hpp"

namespace femesh::cli {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

// ---- option values ---------------------------------------------------------

Point3 point3(const std::vector<double>& v, size_t first = 0) {
  return {v[first], v[first + 1], v[first + 2]};
}

// "B:S" with S 0..5 or u0 u1 v0 v1 w0 w1.
BlockFaceRef parse_block_face(const std::string& text) {
  const auto colon = text.find(':');
  const std::string reason = "expected BLOCK:SIDE, e.g. 0:w1 or 0:5 (sides u0 u1 v0 v1 w0 w1)";
  if (colon == std::string::npos) throw InputError("--block-face", reason);
  BlockFaceRef f;
  try {
    size_t used = 0;
    f.block = std::stoi(text.substr(0, colon), &used);
    if (used != colon) throw InputError("--block-face", reason);
  } catch (const std::logic_error&) {
    throw InputError("--block-face", reason);
  }
  const std::string side = text.substr(colon + 1);
  const std::vector<std::string> names = {"u0", "u1", "v0", "v1", "w0", "w1"};
  const auto it = std::find(names.begin(), names.end(), side);
  if (it != names.end()) {
    f.side = static_cast<int>(it - names.begin());
  } else if (side.size() == 1 && side[0] >= '0' && side[0] <= '5') {
    f.side = side[0] - '0';
  } else {
    throw InputError("--block-face", reason);
  }
  return f;
}

std::vector<std::string> parse_names(const std::string& text, const std::string& option) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    out.push_back(text.substr(start, comma - start));
    start = comma + 1;
  }
  for (const std::string& s : out)
    if (s.empty()) throw InputError(option, "expected names separated by commas, e.g. a,b");
  return out;
}

std::vector<Index> parse_ints(const std::string& text, const std::string& option) {
  std::vector<Index> out;
  for (const std::string& s : parse_names(text, option)) {
    try {
      size_t used = 0;
      const long v = std::stol(s, &used);
      if (used != s.size() || v < -2147483647 || v > 2147483647) throw std::invalid_argument(s);
      out.push_back(static_cast<Index>(v));
    } catch (const std::logic_error&) {
      throw InputError(option, fmt::format("'{}' is not an integer", s));
    }
  }
  return out;
}

// "1-3", "2" -> first, last (range checks are check_model_definition's).
std::pair<int, int> parse_dofs(const std::string& text) {
  const auto dash = text.find('-', 1);
  const std::string a = text.substr(0, dash),
                    b = dash == std::string::npos ? a : text.substr(dash + 1);
  const std::vector<Index> first = parse_ints(a, "--dofs"), last = parse_ints(b, "--dofs");
  if (first.size() != 1 || last.size() != 1)
    throw InputError("--dofs", "expected FIRST-LAST or one dof, e.g. 1-3 (x, y, z = 1, 2, 3)");
  return {first[0], last[0]};
}

// ---- the verbs ----------------------------------------------------------------

struct ModelArgs {
  std::string project;
  std::string part;
  std::string name;
  CommonFlags flags;
  // node / element sets and surfaces
  std::string block_face, ids, union_of, difference, blocks, material_rule;
  std::vector<double> box, sphere, nearest;
  bool surface_only = false, all_nodes = false;
  // materials and sections
  double youngs = 0, nu = 0;
  std::optional<double> density;
  std::string elset, material;
  // boundaries and loads
  std::string nset, surface, dofs = "1-3", step;
  double value = 0;
  std::vector<double> force;
  bool by_area = false;
  // steps
  bool nlgeom = false, no_stresses = false, no_reaction_forces = false, strains = false;
  double period = 1, increment = 0, min_increment = 0;
  int max_increments = 100;
  // parts
  std::string surface_file, element_type;
  std::vector<std::int32_t> labels;  // of a label map (label_map_cli.hpp)
  int label_smooth = LabelSurfaceOptions{}.smoothing_iterations;
  double scale = 1;
  MeshingFlags meshing;  // part add: the options table's rows but the O-grid's
};

// What a verb did, for the summary and the mesh check.
struct VerbResult {
  std::string action;     // "added node set 'fixed' to part 'phalanx'"
  json item;              // the item as stored
  std::string mesh_part;  // mesh this part and evaluate its sets ("" = no)
  std::string set_name;   // the evaluated set to count (full name)
};

using Verb = std::function<VerbResult(ProjectFile&, const ModelArgs&)>;

const std::string& part_of(const ProjectFile& p, const ModelArgs& a) {
  if (a.part.empty()) return p.name;
  const Index i = p.find_part(a.part);
  if (i < 0) {
    std::string names;
    for (const std::string& n : p.part_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("--part", fmt::format("unknown part '{}'; parts: {}", a.part, names));
  }
  return p.part(i).name;
}

// The step a boundary or load goes to: --step, else the last step (a new
// step "step1" when there is none yet).
StepDef& step_of(ProjectFile& p, const ModelArgs& a) {
  auto& steps = p.model.steps;
  if (!a.step.empty()) {
    for (StepDef& s : steps)
      if (s.name == a.step) return s;
    std::string names;
    for (const StepDef& s : steps) names += (names.empty() ? "" : ", ") + s.name;
    throw InputError("--step", fmt::format("unknown step '{}'; steps: {}", a.step,
                                           names.empty() ? "none (add one: project step)" : names));
  }
  if (steps.empty()) {
    StepDef s;
    s.name = "step1";
    steps.push_back(s);
  }
  return steps.back();
}

// Counts of the evaluated set named `full` in the model (nodes, elements or faces).
json evaluated_count(const FeModel& m, const std::string& full) {
  for (const NodeSet& s : m.node_sets)
    if (s.name == full) return {{"name", full}, {"nodes", s.nodes.size()}};
  for (const ElementSet& s : m.element_sets)
    if (s.name == full) return {{"name", full}, {"elements", s.elements.size()}};
  for (const FeSurface& s : m.surfaces)
    if (s.name == full) return {{"name", full}, {"faces", s.faces.size()}};
  return nullptr;
}

void run_verb(const std::string& command, const ModelArgs& a, const Verb& verb) {
  ProjectFile p = read_project(a.project);
  const VerbResult r = verb(p, a);
  check_model_definition(p.model, p.part_names());
  json evaluated = nullptr;
  if (!r.mesh_part.empty()) {
    PhaseLog log = make_phase_log(a.flags);
    const ProjectModelBuild b = build_project_model(p, a.project, log, {.parts = {r.mesh_part}});
    if (!r.set_name.empty()) evaluated = evaluated_count(b.model, r.set_name);
  }
  write_project(a.project, p);  // only once the whole definition checked out
  if (a.flags.json) {
    json j = {{"command", command}, {"project", a.project}, {"action", r.action}, {"item", r.item}};
    if (!evaluated.is_null()) j["evaluated"] = evaluated;
    std::cout << j.dump(2) << "\n";
  } else {
    std::string count;
    if (!evaluated.is_null()) {
      for (const char* k : {"nodes", "elements", "faces"})
        if (evaluated.contains(k)) count = fmt::format(": {} {}", evaluated[k].get<size_t>(), k);
    }
    fmt::print("{}: {}{}\n", a.project, r.action, count);
  }
}

struct VerbApp {
  CLI::App* app;
  std::shared_ptr<ModelArgs> args;
};

VerbApp add_verb(CLI::App& project, const std::string& name, const std::string& description,
                 const std::string& footer, Verb verb) {
  auto args = std::make_shared<ModelArgs>();
  CLI::App* cmd = project.add_subcommand(name, description);
  cmd->add_option("PROJECT", args->project, "Project file NAME.femesh.json")->required();
  add_common_flags(*cmd, args->flags);
  cmd->footer(footer + "\nThe file is written only if the whole model definition checks out.");
  const std::string command =
      "project " + (project.get_name() == "project" ? "" : project.get_name() + " ") + name;
  cmd->callback([args, verb, command] { run_verb(command, *args, verb); });
  return {cmd, args};
}

void add_part_option(const VerbApp& v) {
  v.app->add_option("--part", v.args->part, "The part (default: the first part)");
}

void add_box(const VerbApp& v, const std::string& what) {
  v.app->add_option("--box", v.args->box, "Box XMIN YMIN ZMIN XMAX YMAX ZMAX: " + what)
      ->expected(6)
      ->allow_extra_args(false);
}

// One rule option given, naming the valid ones otherwise.
void exactly_one(const std::string& verb,
                 std::initializer_list<std::pair<const char*, bool>> given) {
  int n = 0;
  std::string valid;
  for (const auto& [name, on] : given) {
    n += on ? 1 : 0;
    valid += (valid.empty() ? "" : ", ") + std::string(name);
  }
  if (n != 1) throw InputError(verb, "give exactly one rule: " + valid);
}

std::string added(const std::string& kind, const std::string& name, const std::string& part) {
  return fmt::format("added {} '{}' to part '{}'", kind, name, part);
}

void register_part(CLI::App& project) {
  CLI::App* part =
      project.add_subcommand("part", "Add a part (a surface with its own blocks) or change one");
  part->require_subcommand(1);
  VerbApp v = add_verb(
      *part, "add", "Add a part: one block around a surface, meshed on its own",
      "Example: femesh project part add p.femesh.json --name lunate --surface lunate.vtp --scale "
      "1000 --element-size 1",
      [](ProjectFile& p, const ModelArgs& a) {
        const MeshSurfaceOptions options = a.meshing.options();
        std::string surface_file = a.surface_file;
        if (is_image_path(surface_file)) {  // a label map: its label's surface beside the project
          if (a.scale != 1.0) throw InputError("--scale", "a label map is in mm by its geometry");
          const std::string stl = label_surface_path_for_project(
              surface_file, a.labels.empty() ? 0 : a.labels.front(), a.project);
          const std::string name = a.name.empty() ? part_name_for_surface(stl) : a.name;
          if (p.find_part(name) >= 0)
            throw InputError(fmt::format("part '{}'", name),
                             "duplicate name: the project has a part of this name");
          surface_file = write_label_surface_for_project(
              surface_file, a.labels, {.smoothing_iterations = a.label_smooth}, a.project, false);
        } else if (!a.labels.empty()) {
          throw InputError("--label", "needs a label map (.nii, .nii.gz, .mha, .mhd, .nrrd)");
        }
        ProjectFile q =
            new_project_from_surface(surface_file, a.scale, options.block, options.seeds);
        ProjectPart part = static_cast<const ProjectPart&>(q);
        if (const json m = a.meshing.given(OptionScope::meshing); !m.empty()) part.meshing = m;
        part.name = a.name.empty() ? part_name_for_surface(surface_file) : a.name;
        part.surface = path_for_project(surface_file, a.project);
        if (!a.element_type.empty()) {
          const auto t = element_type_from_name(a.element_type);
          if (!t)
            throw InputError("--element-type", "expected C3D8, C3D8R, C3D8I, C3D20 or C3D20R");
          part.element_type = *t;
        }
        if (p.find_part(part.name) >= 0)
          throw InputError(fmt::format("part '{}'", part.name),
                           "duplicate name: the project has a part of this name");
        p.more_parts.push_back(part);
        return VerbResult{fmt::format("added part '{}' ({})", part.name, *part.surface),
                          {{"name", part.name},
                           {"surface", *part.surface},
                           {"scale", part.scale},
                           {"element_type", element_type_name(part.element_type)}},
                          "",
                          ""};
      });
  v.app->add_option("--name", v.args->name, "Part name (default: from the surface file)");
  v.app->add_option("--surface", v.args->surface_file,
                    "Surface file: .stl .obj .ply .vtk .vtp; or a label map (.nii .nii.gz .mha "
                    ".mhd .nrrd .nhdr) with --label: its surface is written beside the project as "
                    "NAME_label_N.stl")
      ->required();
  v.app->add_option("--label", v.args->labels, "Of a label map: the label to mesh")
      ->type_name("N");
  v.app->add_option("--label-smooth", v.args->label_smooth,
                    "Of a label map: windowed-sinc smoothing iterations of the label's voxel "
                    "surface")
      ->capture_default_str();
  v.app->add_option("--scale", v.args->scale, "Multiply surface coordinates by S (1000: m to mm)");
  add_new_block_flags(*v.app, v.args->meshing);
  v.app->add_option("--element-type", v.args->element_type,
                    "C3D8 (default), C3D8R, C3D8I, C3D20 or C3D20R");

  v = add_verb(
      *part, "set", "Change a part's element type",
      "Example: femesh project part set p.femesh.json --part lunate --element-type C3D20R",
      [](ProjectFile& p, const ModelArgs& a) {
        const auto t = element_type_from_name(a.element_type);
        if (!t) throw InputError("--element-type", "expected C3D8, C3D8R, C3D8I, C3D20 or C3D20R");
        ProjectPart& part = p.part(p.find_part(part_of(p, a)));
        part.element_type = *t;
        return VerbResult{fmt::format("part '{}' has elements {}", part.name, a.element_type),
                          {{"name", part.name}, {"element_type", a.element_type}},
                          "",
                          ""};
      });
  add_part_option(v);
  v.app->add_option("--element-type", v.args->element_type, "C3D8, C3D8R, C3D8I, C3D20 or C3D20R")
      ->required();
}

void register_sets(CLI::App& project) {
  VerbApp v = add_verb(
      project, "nset", "Add a node set to a part, by one rule",
      "Examples: --box 0 0 0 10 10 5 --surface-only;  --block-face 0:w0;  --sphere 1 2 3 0.5;\n"
      "--nearest 1 2 3;  --ids 1,2,3 (part-local ids);  --union a,b;  --difference a,b",
      [](ProjectFile& p, const ModelArgs& a) {
        exactly_one("project nset", {{"--block-face", !a.block_face.empty()},
                                     {"--box", !a.box.empty()},
                                     {"--sphere", !a.sphere.empty()},
                                     {"--nearest", !a.nearest.empty()},
                                     {"--ids", !a.ids.empty()},
                                     {"--union", !a.union_of.empty()},
                                     {"--difference", !a.difference.empty()}});
        NodeSetDef d{a.name, part_of(p, a), {}};
        if (!a.block_face.empty()) {
          d.rule = node_rule::BlockFace{parse_block_face(a.block_face)};
        } else if (!a.box.empty()) {
          d.rule = node_rule::Box{point3(a.box), point3(a.box, 3), a.surface_only};
        } else if (!a.sphere.empty()) {
          d.rule = node_rule::Sphere{point3(a.sphere), a.sphere[3], a.surface_only};
        } else if (!a.nearest.empty()) {
          d.rule = node_rule::Nearest{point3(a.nearest)};
        } else if (!a.ids.empty()) {
          d.rule = node_rule::Ids{parse_ints(a.ids, "--ids")};
        } else if (!a.union_of.empty()) {
          d.rule = node_rule::Union{parse_names(a.union_of, "--union")};
        } else {
          const std::vector<std::string> ab = parse_names(a.difference, "--difference");
          if (ab.size() != 2) throw InputError("--difference", "expected A,B (A minus B)");
          d.rule = node_rule::Difference{ab[0], ab[1]};
        }
        p.model.node_sets.push_back(d);
        return VerbResult{added("node set", d.name, d.part), to_json(d), d.part,
                          d.part + "_" + d.name};
      });
  v.app->add_option("--name", v.args->name, "Set name (letters, digits, _)")->required();
  add_part_option(v);
  v.app->add_option("--block-face", v.args->block_face, "Exterior block face BLOCK:SIDE (0:w1)");
  add_box(v, "the nodes inside");
  v.app->add_option("--sphere", v.args->sphere, "Sphere X Y Z R: the nodes inside")->expected(4);
  v.app->add_option("--nearest", v.args->nearest, "Point X Y Z: its nearest node")->expected(3);
  v.app->add_option("--ids", v.args->ids, "Part-local node ids, 1-based: 1,2,3");
  v.app->add_option("--union", v.args->union_of, "Union of sets A,B,...");
  v.app->add_option("--difference", v.args->difference, "Difference A,B: A minus B");
  v.app->add_flag("--surface-only", v.args->surface_only,
                  "With --box or --sphere: only the nodes on the part's boundary");

  v = add_verb(project, "elset", "Add an element set to a part, by one rule",
               "Examples: --blocks 0,2;  --box 0 0 0 10 10 5 [--all-nodes];  --material bone",
               [](ProjectFile& p, const ModelArgs& a) {
                 exactly_one("project elset", {{"--blocks", !a.blocks.empty()},
                                               {"--box", !a.box.empty()},
                                               {"--material", !a.material_rule.empty()}});
                 ElementSetDef d{a.name, part_of(p, a), {}};
                 if (!a.blocks.empty()) {
                   d.rule = element_rule::Blocks{parse_ints(a.blocks, "--blocks")};
                 } else if (!a.box.empty()) {
                   d.rule = element_rule::Box{point3(a.box), point3(a.box, 3), a.all_nodes};
                 } else {
                   d.rule = element_rule::Material{a.material_rule};
                 }
                 p.model.element_sets.push_back(d);
                 return VerbResult{added("element set", d.name, d.part), to_json(d), d.part,
                                   d.part + "_" + d.name};
               });
  v.app->add_option("--name", v.args->name, "Set name (letters, digits, _)")->required();
  add_part_option(v);
  v.app->add_option("--blocks", v.args->blocks, "Block ids B1,B2,...");
  add_box(v, "the elements whose centroid is inside");
  v.app->add_flag("--all-nodes", v.args->all_nodes,
                  "With --box: every node inside, not the centroid");
  v.app->add_option("--material", v.args->material_rule, "The elements of this material");

  v = add_verb(project, "surface", "Add a surface (boundary element faces) to a part",
               "Examples: --block-face 0:w1;  --box 0 0 30 20 20 40 (faces with every node inside)",
               [](ProjectFile& p, const ModelArgs& a) {
                 exactly_one("project surface",
                             {{"--block-face", !a.block_face.empty()}, {"--box", !a.box.empty()}});
                 SurfaceDef d{a.name, part_of(p, a), {}};
                 if (!a.block_face.empty()) {
                   d.rule = surface_rule::BlockFace{parse_block_face(a.block_face)};
                 } else {
                   d.rule = surface_rule::Box{point3(a.box), point3(a.box, 3)};
                 }
                 p.model.surfaces.push_back(d);
                 return VerbResult{added("surface", d.name, d.part), to_json(d), d.part,
                                   d.part + "_" + d.name};
               });
  v.app->add_option("--name", v.args->name, "Surface name (letters, digits, _)")->required();
  add_part_option(v);
  v.app->add_option("--block-face", v.args->block_face, "Exterior block face BLOCK:SIDE (0:w1)");
  add_box(v, "the boundary faces whose nodes are all inside");
}

void register_material_verbs(CLI::App& project) {
  VerbApp v =
      add_verb(project, "material", "Add a linear elastic material",
               "Example: femesh project material p.femesh.json --name bone --E 17000 --nu 0.3",
               [](ProjectFile& p, const ModelArgs& a) {
                 MaterialDef m{a.name, a.youngs, a.nu, a.density};
                 p.model.materials.push_back(m);
                 return VerbResult{fmt::format("added material '{}'", m.name), to_json(m), "", ""};
               });
  v.app->add_option("--name", v.args->name, "Material name")->required();
  v.app->add_option("--E", v.args->youngs, "Young's modulus (> 0, e.g. MPa)")->required();
  v.app->add_option("--nu", v.args->nu, "Poisson's ratio in (-1, 0.5)")->required();
  v.app->add_option("--density", v.args->density, "Density (> 0, e.g. tonne/mm^3)");

  v = add_verb(project, "section", "Assign a material to an element set of a part",
               "Example: femesh project section p.femesh.json --elset elements --material bone\n"
               "Every part has the element set 'elements' (all of them). A part without a section "
               "gets the first material.",
               [](ProjectFile& p, const ModelArgs& a) {
                 SectionDef s{part_of(p, a), a.elset, a.material};
                 p.model.sections.push_back(s);
                 return VerbResult{
                     fmt::format("assigned material '{}' to element set '{}' of part '{}'",
                                 s.material, s.element_set, s.part),
                     to_json(s), "", ""};
               });
  add_part_option(v);
  v.app->add_option("--elset", v.args->elset, "Element set")->required();
  v.app->add_option("--material", v.args->material, "Material")->required();
}

void register_loads(CLI::App& project) {
  VerbApp v =
      add_verb(project, "bc", "Fix or prescribe degrees of freedom of a node set",
               "Example: femesh project bc p.femesh.json --nset fixed --dofs 1-3\n"
               "Without --step the boundary holds from the start (model data).",
               [](ProjectFile& p, const ModelArgs& a) {
                 const auto [first, last] = parse_dofs(a.dofs);
                 BoundaryDef b{part_of(p, a), a.nset, first, last, a.value};
                 std::string where = "the model data";
                 if (a.step.empty()) {
                   p.model.boundaries.push_back(b);
                 } else {
                   StepDef& s = step_of(p, a);
                   s.boundaries.push_back(b);
                   where = "step '" + s.name + "'";
                 }
                 return VerbResult{fmt::format("added boundary on '{}' (dofs {}-{} = {}) to {}",
                                               b.node_set, first, last, b.value, where),
                                   to_json(b), "", ""};
               });
  add_part_option(v);
  v.app->add_option("--nset", v.args->nset, "Node set")->required();
  v.app->add_option("--dofs", v.args->dofs, "Degrees of freedom FIRST-LAST (1-3 = x..z)")
      ->capture_default_str();
  v.app->add_option("--value", v.args->value, "Prescribed displacement (default 0: fixed)");
  v.app->add_option("--step", v.args->step, "Step (default: from the start)");

  v = add_verb(project, "load", "Spread a total force over a node set, in a step",
               "Example: femesh project load p.femesh.json --nset tip --force 0 0 -100 --by-area\n"
               "Without --step: the last step (a new step 'step1' if there is none).",
               [](ProjectFile& p, const ModelArgs& a) {
                 ForceDef f{part_of(p, a), a.nset, point3(a.force),
                            a.by_area ? ForceDistribution::area : ForceDistribution::equal};
                 StepDef& s = step_of(p, a);
                 s.forces.push_back(f);
                 return VerbResult{
                     fmt::format("added force ({}, {}, {}) on '{}' to step '{}'", f.total[0],
                                 f.total[1], f.total[2], f.node_set, s.name),
                     to_json(f), a.by_area ? f.part : "", ""};
               });
  add_part_option(v);
  v.app->add_option("--nset", v.args->nset, "Node set")->required();
  v.app->add_option("--force", v.args->force, "Total force FX FY FZ")->expected(3)->required();
  v.app->add_flag("--by-area", v.args->by_area,
                  "Weight the nodes by their boundary area (default: equal shares)");
  v.app->add_option("--step", v.args->step, "Step (default: the last)");

  v = add_verb(project, "pressure", "Put a uniform pressure on a surface, in a step",
               "Example: femesh project pressure p.femesh.json --surface distal --value 1.0\n"
               "Positive pressure pushes into the elements. Without --step: the last step.",
               [](ProjectFile& p, const ModelArgs& a) {
                 PressureDef d{part_of(p, a), a.surface, a.value};
                 StepDef& s = step_of(p, a);
                 s.pressures.push_back(d);
                 return VerbResult{fmt::format("added pressure {} on '{}' to step '{}'", d.value,
                                               d.surface, s.name),
                                   to_json(d), "", ""};
               });
  add_part_option(v);
  v.app->add_option("--surface", v.args->surface, "Surface")->required();
  v.app->add_option("--value", v.args->value, "Pressure")->required();
  v.app->add_option("--step", v.args->step, "Step (default: the last)");

  v = add_verb(project, "step", "Add a static step",
               "Example: femesh project step p.femesh.json --name load --nlgeom\n"
               "Output: nodal U and RF, element S (unless turned off), E with --strains.",
               [](ProjectFile& p, const ModelArgs& a) {
                 StepDef s;
                 s.name = a.name;
                 s.nlgeom = a.nlgeom;
                 s.time_period = a.period;
                 s.initial_increment = a.increment > 0 ? a.increment : a.period;
                 s.min_increment = a.min_increment > 0 ? a.min_increment : 1e-5 * a.period;
                 s.max_increments = a.max_increments;
                 s.output.reaction_forces = !a.no_reaction_forces;
                 s.output.stresses = !a.no_stresses;
                 s.output.strains = a.strains;
                 p.model.steps.push_back(s);
                 return VerbResult{fmt::format("added step '{}'", s.name), to_json(s), "", ""};
               });
  v.app->add_option("--name", v.args->name, "Step name")->required();
  v.app->add_flag("--nlgeom", v.args->nlgeom, "Geometric nonlinearity (large displacements)");
  v.app->add_option("--period", v.args->period, "Time period (> 0)")->capture_default_str();
  v.app->add_option("--increment", v.args->increment, "Initial increment (default: the period)");
  v.app->add_option("--min-increment", v.args->min_increment, "Minimum increment");
  v.app->add_option("--max-increments", v.args->max_increments, "Maximum number of increments")
      ->capture_default_str();
  v.app->add_flag("--no-stresses", v.args->no_stresses, "No element stress output");
  v.app->add_flag("--no-reaction-forces", v.args->no_reaction_forces, "No reaction force output");
  v.app->add_flag("--strains", v.args->strains, "Element strain output too");
}

}  // namespace

void register_project_model(CLI::App& project) {
  register_part(project);
  register_sets(project);
  register_material_verbs(project);
  register_loads(project);
}

bool build_as_model(const std::string& project, const std::vector<std::string>& outputs) {
  for (const std::string& o : outputs) {
    const OutputFormat f = output_format_of_path(o);
    if (f == OutputFormat::feb || f == OutputFormat::msh) return true;
  }
  const ProjectFile p = read_project(project);
  for (Index i = 0; i < p.num_parts(); ++i)
    if (!p.part(i).materials.is_null()) return true;
  return p.num_parts() > 1 || !p.model.empty();
}

void run_model_build(const std::string& project, const std::vector<std::string>& outputs,
                     const CommonFlags& flags) {
  bool solver_deck = false;
  for (const std::string& o : outputs) {
    const OutputFormat f = output_format_of_path(o);
    solver_deck = solver_deck || f == OutputFormat::inp || f == OutputFormat::feb;
    check_writable(o);
  }
  PhaseLog log = make_phase_log(flags);
  const ProjectFile p = log.run("read project", [&] { return read_project(project); });
  const ProjectModelBuild b =
      build_project_model(p, project, log, {.parts = {}, .for_solving = solver_deck});
  std::vector<std::string> warnings;
  for (const PartBuild& part : b.parts) {
    for (const std::string& w : part.result.warnings) warnings.push_back(part.name + ": " + w);
  }
  print_warnings(warnings);
  const FeModel& m = b.model;
  const CtCellArrays ct_arrays = ct_cell_arrays(b);
  log.run("write", [&] {
    for (const std::string& o : outputs) write_model_by_extension(o, m, ct_arrays.options());
  });
  if (flags.json) {
    json j = {{"command", "project build"}, {"project", project}};
    json parts = json::array();
    for (const PartBuild& part : b.parts) {
      const FePart& fp = *std::find_if(m.parts.begin(), m.parts.end(),
                                       [&](const FePart& x) { return x.name == part.name; });
      parts.push_back({{"name", part.name},
                       {"element_type", element_type_name(fp.element_type)},
                       {"first_node", fp.first_node + 1},
                       {"nodes", fp.num_nodes},
                       {"first_element", fp.first_element + 1},
                       {"elements", fp.num_elements},
                       {"mesh", mesh_counts_json(part.result.mesh)},
                       {"quality", to_json(part.result.summary)},
                       {"warnings", part.result.warnings}});
      if (part.ct) parts.back()["materials"] = to_json(*part.ct, *part.ct_settings);
    }
    j["parts"] = parts;
    json sets = json::array();
    for (const NodeSet& s : m.node_sets)
      sets.push_back({{"name", s.name}, {"nodes", s.nodes.size()}});
    j["node_sets"] = sets;
    sets = json::array();
    for (const ElementSet& s : m.element_sets)
      sets.push_back({{"name", s.name}, {"elements", s.elements.size()}});
    j["element_sets"] = sets;
    sets = json::array();
    for (const FeSurface& s : m.surfaces)
      sets.push_back({{"name", s.name}, {"faces", s.faces.size()}});
    j["surfaces"] = sets;
    json sections = json::array();
    for (const SolidSection& s : m.sections)
      sections.push_back({{"element_set", s.element_set}, {"material", s.material}});
    j["sections"] = sections;
    json steps = json::array();
    for (const Step& s : m.steps) {
      Vec3 force = Vec3::Zero();
      for (const NodalForces& f : s.forces)
        for (const Vec3& v : f.forces) force += v;
      steps.push_back({{"name", s.name},
                       {"nlgeom", s.nlgeom},
                       {"boundaries", s.boundaries.size()},
                       {"nodal_forces", s.forces.size()},
                       {"pressures", s.pressures.size()},
                       {"total_nodal_force", {force[0], force[1], force[2]}}});
    }
    j["steps"] = steps;
    j["nodes"] = m.num_nodes();
    j["elements"] = m.num_elements();
    j["warnings"] = warnings;
    j["outputs"] = outputs;
    j["phases"] = phases_json(log);
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print(
        "{}: {} parts, {} nodes, {} elements, {} node sets, {} element sets, {} surfaces, "
        "{} steps, {:.2f} s\n",
        project, m.parts.size(), m.num_nodes(), m.num_elements(), m.node_sets.size(),
        m.element_sets.size(), m.surfaces.size(), m.steps.size(), log.total_seconds());
    for (const std::string& o : outputs) fmt::print("wrote {}\n", o);
  }
}

}  // namespace femesh::cli

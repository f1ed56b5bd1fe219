// femesh project materials: sets (or clears) a part's "materials" object, the
// CT-material settings `project build` applies (image/ct_materials_json.hpp,
// docs/materials.md).
//
// The options are those of `femesh materials`, merged over what the part has
// (so `--bins 5` alone changes only the bins). The image path is stored
// relative to the project file. Before the file is written the part is meshed
// and its elements sampled, so a bad setting, an unreadable image or a mesh
// outside the image fails now, naming it, and leaves the file byte-identical
// (cost: one build of that part and one read of the image).
#include "cmd_project_materials.hpp"

#include <fmt/format.h>

#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "ct_material_options.hpp"
#include "femesh/core/error.hpp"
#include "femesh/project/project_json.hpp"
#include "femesh/project/build_project_model.hpp"

namespace femesh::cli {
namespace {

struct ProjectMaterialsArgs {
  std::string project;
  std::string part;  // empty: the first part
  std::string settings_file;
  bool clear = false;
  CtMaterialArgs ct;
  CommonFlags flags;
};

void run_project_materials(const ProjectMaterialsArgs& a) {
  PhaseLog log = make_phase_log(a.flags);
  ProjectFile p = log.run("read project", [&] { return read_project(a.project); });
  const Index index = a.part.empty() ? 0 : p.find_part(a.part);
  if (index < 0) throw InputError("--part", fmt::format("the project has no part '{}'", a.part));
  ProjectPart& part = p.part(index);

  std::optional<ProjectModelBuild> built;
  if (a.clear) {
    part.materials = nullptr;
  } else {
    nlohmann::json base =
        a.settings_file.empty() ? part.materials : read_ct_settings_file(a.settings_file);
    nlohmann::json j = merge_ct_material_options(std::move(base), a.ct);
    // A path from the command line is relative to here; the file stores it
    // relative to the project.
    if (!a.ct.image.empty()) j["image"] = path_for_project(a.ct.image, a.project);
    if (!a.settings_file.empty() && a.ct.image.empty() && j.contains("image") &&
        j["image"].is_string()) {
      const std::filesystem::path image = j["image"].get<std::string>();
      if (image.is_relative()) {
        j["image"] = path_for_project(std::filesystem::path(a.settings_file).parent_path() / image,
                                      a.project);
      }
    }
    (void)ct_material_settings_from_json(j, "command line", "");
    part.materials = j;
    // Prove it: mesh the part and sample it, before anything is written.
    built = build_project_model(p, a.project, log, {.parts = {part.name}});
  }
  log.run("write project", [&] { write_project(a.project, p); });

  const PartBuild* b = built ? &built->parts.front() : nullptr;
  if (a.flags.json) {
    nlohmann::json j = {{"command", "project materials"},
                        {"project", a.project},
                        {"part", part.name},
                        {"cleared", a.clear}};
    if (b != nullptr) j["materials"] = to_json(*b->ct, *b->ct_settings);
    j["phases"] = phases_json(log);
    std::cout << j.dump(2) << "\n";
    return;
  }
  if (b == nullptr) {
    fmt::print("{}: part {} has no CT materials now\n", a.project, part.name);
    return;
  }
  for (const std::string& w : b->ct->warnings) print_warnings({w});
  fmt::print("{}: part {}: {} elements sampled from {}, {} materials\n", a.project, part.name,
             b->ct->values.hu.size(), part.materials["image"].get<std::string>(),
             b->ct->bins.bins.size());
  fmt::print("{:>4} {:>12} {:>8} {:>12} {:>10}\n", "id", "E (MPa)", "nu", "rho (g/cm3)",
             "elements");
  for (size_t k = 0; k < b->ct->bins.bins.size(); ++k) {
    const MaterialBin& m = b->ct->bins.bins[k];
    fmt::print("{:>4} {:>12.6g} {:>8.4g} {:>12.4g} {:>10}\n", k, m.modulus, m.poisson_ratio,
               m.density, m.num_elements);
  }
}

}  // namespace

void register_project_materials(CLI::App& project) {
  auto a = std::make_shared<ProjectMaterialsArgs>();
  CLI::App* cmd = project.add_subcommand(
      "materials",
      "Set a part's CT materials (applied by project build): the options of femesh materials");
  cmd->add_option("PROJECT", a->project, "Project file (.femesh.json)")->required();
  cmd->add_option("--part", a->part, "The part (default: the first)");
  cmd->add_option("--settings", a->settings_file,
                  "JSON settings (a \"materials\" object); options override it");
  cmd->add_flag("--clear", a->clear, "Remove the part's CT materials");
  add_ct_material_options(*cmd, a->ct);
  add_common_flags(*cmd, a->flags);
  cmd->callback([a] { run_project_materials(*a); });
}

}  // namespace femesh::cli

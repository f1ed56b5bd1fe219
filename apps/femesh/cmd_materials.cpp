// femesh materials MESH_OR_PROJECT --image CT -o OUT... : bone materials from CT.
//
// Reads a hex mesh (.vtu .vtk .inp) or builds a project (*.femesh.json), reads
// the CT (read_image.hpp), samples every element (sample_elements.hpp), groups
// the moduli into materials (material_bins.hpp) and writes, by extension:
//   .inp   the complete model (write_inp_model): the part, one element set,
//          *MATERIAL / *ELASTIC (/ *DENSITY with --density) and *SOLID SECTION per bin
//   .feb   the same model for FEBio (write_feb): a material per domain
//   .vtu   the mesh with cell data hu, density, modulus, material_id, num_voxels
//   .json  the materials table and the summary (the --json summary, as a file)
//   .html  the quality report with the moduli's histogram and the materials table
// Settings may come from --settings FILE (a "materials" object, ct_materials_json.hpp);
// options given on the command line override it.
#include <fmt/format.h>

#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "ct_material_options.hpp"
#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/image/ct_materials.hpp"
#include "femesh/image/ct_materials_json.hpp"
#include "femesh/image/read_image.hpp"
#include "femesh/io/read_hex_mesh.hpp"
#include "femesh/io/write_by_extension.hpp"
#include "femesh/io/write_vtu.hpp"
#include "femesh/model/add_part.hpp"
#include "femesh/model/ct_material_sections.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/quality/check_hex_topology.hpp"
#include "femesh/quality/quality_report_html.hpp"
#include "option_values.hpp"
#include "output_checks.hpp"

namespace femesh::cli {
namespace {

struct MaterialsArgs {
  std::string input;
  std::string settings_file;
  std::vector<std::string> outputs;
  CtMaterialArgs ct;  // overrides of the settings
  std::string part_name = "bone";
  CommonFlags flags;
};

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

std::string extension_of(const std::string& path) {
  return std::filesystem::path(path).extension().string();
}

// The settings as JSON: the file's, then each option given on the command line.
CtMaterialSettings settings_of(const MaterialsArgs& a) {
  nlohmann::json j = nlohmann::json::object();
  std::string where = "command line";
  if (!a.settings_file.empty()) {
    j = read_ct_settings_file(a.settings_file);
    where = a.settings_file;
  }
  // Errors name the JSON pointer; on the command line, name the option too.
  return ct_material_settings_from_json(merge_ct_material_options(j, a.ct), where, "");
}

void run_materials(const MaterialsArgs& a) {
  for (const std::string& o : a.outputs) {
    const std::string ext = extension_of(o);
    if (ext != ".inp" && ext != ".feb" && ext != ".msh" && ext != ".vtu" && ext != ".json" &&
        ext != ".html") {
      throw InputError(o, "unknown output extension (valid: .inp, .feb, .msh, .vtu, .json, .html)");
    }
    check_writable(o);
  }
  const CtMaterialSettings s = settings_of(a);
  std::vector<NamedFile> inputs = ends_with(a.input, ".femesh.json")
                                      ? project_inputs(a.input)
                                      : std::vector<NamedFile>{{a.input, "the mesh"}};
  inputs.push_back({a.settings_file, "the settings"});
  inputs.push_back({s.image, "the CT image"});
  check_outputs_apart(inputs, named_files(a.outputs, "-o"));
  PhaseLog log = make_phase_log(a.flags);
  std::vector<std::string> warnings;

  HexMesh mesh;
  if (ends_with(a.input, ".femesh.json")) {
    const ProjectFile project = log.run("read project", [&] { return read_project(a.input); });
    ProjectBuildResult built = build_project(project, a.input, log);
    for (const std::string& w : built.warnings) warnings.push_back(w);
    mesh = std::move(built.mesh);
  } else {
    mesh = log.run("read mesh", [&] { return read_hex_mesh(a.input); });
  }
  const ImageReadResult image = log.run(
      "read image", [&] { return read_image_with_report(s.image, {.file_frame = s.image_frame}); });
  const CtMaterialsResult ct =
      log.run("sample and bin", [&] { return compute_ct_materials(mesh, s, image); });
  const ElementCtValues& v = ct.values;
  const MaterialBins& bins = ct.bins;
  for (const std::string& w : ct.warnings) warnings.push_back(w);
  print_warnings(warnings);
  nlohmann::json summary = to_json(ct, s);
  summary["warnings"] = warnings;

  log.run("write", [&] {
    FeModel model;
    bool model_built = false;
    auto ensure_model = [&] {
      if (model_built) return;
      model.heading = "femesh materials of " + a.input + " from " + s.image;
      const AddedPart part = add_part(model, mesh, {.name = a.part_name});
      assign_ct_materials(model, static_cast<size_t>(part.part), bins.element_bin, bins.bins,
                          {.density = s.density});
      model_built = true;
    };
    std::vector<std::int32_t> material_id = bins.element_bin;
    for (const std::string& o : a.outputs) {
      const std::string ext = extension_of(o);
      if (ext == ".vtu") {
        VtuWriteOptions options;
        options.cell_arrays = {{"hu", 1, &v.hu},
                               {"density", 1, &v.density},
                               {"modulus", 1, &v.modulus},
                               {"material_id", 1, &material_id},
                               {"num_voxels", 1, &v.num_voxels}};
        write_vtu(o, mesh, nullptr, options);
      } else if (ext == ".json") {
        write_file_atomically(o, summary.dump(2) + "\n");
      } else if (ext == ".html") {
        const HexQuality q = compute_hex_quality(mesh.nodes, mesh.hexes);
        QualityReport r = make_quality_report(a.input, mesh, q, check_hex_topology(mesh));
        r.materials = report_materials(ct, s, a.part_name);
        write_quality_report_html(o, r);
      } else {  // .inp, .feb, .msh: the model
        ensure_model();
        write_model_by_extension(o, model);
      }
    }
  });

  if (a.flags.json) {
    nlohmann::json j = summary;
    j["command"] = "materials";
    j["input"] = a.input;
    j["outputs"] = a.outputs;
    j["phases"] = phases_json(log);
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("{} elements sampled from {} ({}, {} x {} x {} voxels) by {}\n", v.hu.size(), s.image,
             image.format, image.image.dims[0], image.image.dims[1], image.image.dims[2],
             sampling_method_name(s.sampling.method));
  fmt::print("{:>4} {:>12} {:>8} {:>12} {:>10}\n", "id", "E (MPa)", "nu", "rho (g/cm3)",
             "elements");
  for (size_t b = 0; b < bins.bins.size(); ++b) {
    const MaterialBin& m = bins.bins[b];
    fmt::print("{:>4} {:>12.6g} {:>8.4g} {:>12.4g} {:>10}\n", b, m.modulus, m.poisson_ratio,
               m.density, m.num_elements);
  }
  for (const std::string& o : a.outputs) fmt::print("wrote {}\n", o);
}

}  // namespace

void register_materials(CLI::App& app) {
  auto a = std::make_shared<MaterialsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "materials", "Bone materials from CT: per-element HU, density and modulus, in bins");
  cmd->add_option("MESH_OR_PROJECT", a->input,
                  "Hex mesh (.vtu .vtk .inp) or project (.femesh.json)")
      ->required();
  cmd->add_option("-o,--output", a->outputs,
                  "Outputs: .inp .feb .vtu .json .html (quality report with the moduli), "
                  "several allowed")
      ->required();
  cmd->add_option("--settings", a->settings_file,
                  "JSON settings (a \"materials\" object, docs/materials.md); options override it");
  add_ct_material_options(*cmd, a->ct);
  cmd->add_option("--part-name", a->part_name, "Name of the part in .inp / .feb (default bone)");
  add_common_flags(*cmd, a->flags);
  cmd->callback([a] { run_materials(*a); });
}

}  // namespace femesh::cli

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
// Settings may come from --settings FILE (a "materials" object, ct_materials_json.hpp);
// options given on the command line override it.
#include <fmt/format.h>

#include <fstream>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/image/ct_material_sections.hpp"
#include "femesh/image/ct_materials_json.hpp"
#include "femesh/image/read_image.hpp"
#include "femesh/io/read_hex_mesh.hpp"
#include "femesh/io/write_feb.hpp"
#include "femesh/io/write_inp_model.hpp"
#include "femesh/io/write_vtu.hpp"
#include "femesh/mesh/build_project.hpp"
#include "femesh/model/add_part.hpp"
#include "option_values.hpp"

namespace femesh::cli {
namespace {

struct MaterialsArgs {
  std::string input;
  std::string settings_file;
  std::vector<std::string> outputs;
  // Overrides of the settings (empty / NaN: not given).
  std::string image, image_frame, surface_frame, method, power_law, law, binning, boundaries,
      bin_modulus, poisson_ratios;
  double alpha = NAN, beta = NAN, min_density = NAN, min_modulus = NAN, gap = NAN,
         homogeneous_modulus = NAN, poisson = NAN, metal_threshold = NAN;
  int gauss_points = 0, bins = 0;
  bool density = false;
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
    std::ifstream in(a.settings_file);
    if (!in) throw InputError(a.settings_file, "cannot open the settings file");
    try {
      j = nlohmann::json::parse(in);
    } catch (const nlohmann::json::exception& e) {
      throw InputError(a.settings_file, std::string("not valid JSON: ") + e.what());
    }
    if (j.contains("materials")) j = j["materials"];
    where = a.settings_file;
  }
  if (!a.image.empty()) j["image"] = a.image;
  if (!a.image_frame.empty()) j["image_frame"] = a.image_frame;
  if (!a.surface_frame.empty()) j["surface_frame"] = a.surface_frame;
  if (!a.method.empty()) j["method"] = a.method;
  if (a.gauss_points != 0) j["gauss_points"] = a.gauss_points;
  if (!std::isnan(a.alpha)) j["calibration"]["alpha"] = a.alpha;
  if (!std::isnan(a.beta)) j["calibration"]["beta"] = a.beta;
  if (!std::isnan(a.min_density)) j["calibration"]["min_density"] = a.min_density;
  if (!a.power_law.empty()) j["power_law"] = a.power_law;
  if (!a.law.empty()) {
    const std::vector<double> v = parse_numbers(a.law, "--law");
    if (v.size() != 3) throw InputError("--law", "expected a,b,c (E = a + b rho^c)");
    j["power_law"] = {{"a", v[0]}, {"b", v[1]}, {"c", v[2]}};
  }
  if (!std::isnan(a.min_modulus)) j["min_modulus"] = a.min_modulus;
  if (!a.binning.empty()) j["binning"]["method"] = a.binning;
  if (a.bins != 0) j["binning"]["num_bins"] = a.bins;
  if (!a.boundaries.empty())
    j["binning"]["boundaries"] = parse_numbers(a.boundaries, "--boundaries");
  if (!std::isnan(a.gap)) j["binning"]["gap"] = a.gap;
  if (!a.bin_modulus.empty()) j["binning"]["bin_modulus"] = a.bin_modulus;
  if (!std::isnan(a.homogeneous_modulus))
    j["binning"]["homogeneous_modulus"] = a.homogeneous_modulus;
  if (!std::isnan(a.poisson)) j["poisson_ratio"] = a.poisson;
  if (!a.poisson_ratios.empty())
    j["poisson_ratios"] = parse_numbers(a.poisson_ratios, "--poisson-ratios");
  if (a.density) j["density"] = true;
  if (!std::isnan(a.metal_threshold)) j["metal_threshold"] = a.metal_threshold;
  if (!j.contains("image")) throw InputError("--image", "is required (a CT image or DICOM folder)");
  if (!j.contains("calibration")) {
    throw InputError("--alpha",
                     "the density calibration rho = alpha + beta * HU is required "
                     "(--alpha, --beta from your phantom)");
  }
  // Errors name the JSON pointer; on the command line, name the option too.
  return ct_material_settings_from_json(j, where, "");
}

nlohmann::json summary_json(const CtMaterialSettings& s, const ImageReadResult& image,
                            const ElementCtValues& v, const MaterialBins& bins) {
  nlohmann::json table = nlohmann::json::array();
  for (size_t b = 0; b < bins.bins.size(); ++b) {
    const MaterialBin& m = bins.bins[b];
    table.push_back({{"id", b},
                     {"modulus", m.modulus},
                     {"poisson_ratio", m.poisson_ratio},
                     {"density", m.density},
                     {"num_elements", m.num_elements},
                     {"modulus_min", m.lo},
                     {"modulus_max", m.hi}});
  }
  auto range = [](const std::vector<double>& x) {
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    double sum = 0;
    for (double y : x) sum += y;
    return nlohmann::json{{"min", *lo}, {"mean", sum / x.size()}, {"max", *hi}};
  };
  nlohmann::json metal{{"threshold", s.sampling.metal_threshold},
                       {"num_voxels", v.metal.num_voxels},
                       {"num_elements", v.metal.num_elements}};
  if (v.metal.num_voxels > 0) {
    metal["max_hu"] = v.metal.max_hu;
    metal["bounds"] = {{v.metal.bounds.min[0], v.metal.bounds.min[1], v.metal.bounds.min[2]},
                       {v.metal.bounds.max[0], v.metal.bounds.max[1], v.metal.bounds.max[2]}};
  }
  return {{"settings", to_json(s)},
          {"image",
           {{"format", image.format},
            {"file_frame", frame_name(image.file_frame)},
            {"dims", image.image.dims}}},
          {"num_elements", v.hu.size()},
          {"num_fallback", v.num_fallback},
          {"hu", range(v.hu)},
          {"density", range(v.density)},
          {"modulus", range(v.modulus)},
          {"metal", metal},
          {"units", {{"modulus", "MPa"}, {"density", "g/cm^3"}, {"hu", "HU"}}},
          {"materials", table}};
}

void run_materials(const MaterialsArgs& a) {
  for (const std::string& o : a.outputs) {
    const std::string ext = extension_of(o);
    if (ext != ".inp" && ext != ".feb" && ext != ".vtu" && ext != ".json") {
      throw InputError(o, "unknown output extension (valid: .inp, .feb, .vtu, .json)");
    }
    check_writable(o);
  }
  const CtMaterialSettings s = settings_of(a);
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
  SamplingOptions sampling = s.sampling;
  sampling.mesh_frame = s.surface_frame;
  const ElementCtValues v = log.run(
      "sample", [&] { return sample_elements(mesh, image.image, s.density_modulus, sampling); });
  const MaterialBins bins =
      log.run("bin", [&] { return bin_materials(v.modulus, v.density, s.binning); });
  if (v.metal.num_voxels > 0) {
    const Bounds& b = v.metal.bounds;
    warnings.push_back(fmt::format(
        "{} voxels above {} HU (metal?) in {} elements, up to {} HU, within [{:.4g}, {:.4g}, "
        "{:.4g}] .. [{:.4g}, {:.4g}, {:.4g}] (LPS mm)",
        v.metal.num_voxels, s.sampling.metal_threshold, v.metal.num_elements, v.metal.max_hu,
        b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2]));
  }
  if (v.num_fallback > 0) {
    warnings.push_back(fmt::format(
        "{} elements contain no voxel centre: their HU is integrated (gauss_hu) instead",
        v.num_fallback));
  }
  print_warnings(warnings);
  const nlohmann::json summary = summary_json(s, image, v, bins);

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
      } else if (ext == ".inp") {
        ensure_model();
        write_inp_model(o, model);
      } else {
        ensure_model();
        write_feb(o, model);
      }
    }
  });

  if (a.flags.json) {
    nlohmann::json j = summary;
    j["command"] = "materials";
    j["input"] = a.input;
    j["outputs"] = a.outputs;
    j["warnings"] = warnings;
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
  cmd->add_option("--image", a->image, "CT: .nii .nii.gz .mha .mhd .nrrd .nhdr or a DICOM folder");
  cmd->add_option("-o,--output", a->outputs, "Outputs: .inp .feb .vtu .json (several allowed)")
      ->required();
  cmd->add_option("--settings", a->settings_file,
                  "JSON settings (a \"materials\" object, docs/materials.md); options override it");
  cmd->add_option("--image-frame", a->image_frame,
                  "Frame of the image file's coordinates: auto (default: NIfTI ras, others lps), "
                  "lps, ras");
  cmd->add_option("--surface-frame", a->surface_frame,
                  "Frame of the mesh's coordinates: lps (default) or ras");
  cmd->add_option("--method", a->method,
                  "voxel_mean, voxel_median, voxel_max, gauss_hu (default), gauss_modulus");
  cmd->add_option("--gauss-points", a->gauss_points,
                  "Gauss points per direction, 1..5 (default 3)");
  cmd->add_option("--alpha", a->alpha, "Calibration rho = alpha + beta HU: alpha (g/cm^3)");
  cmd->add_option("--beta", a->beta, "Calibration: beta (g/cm^3 per HU)");
  cmd->add_option("--min-density", a->min_density, "Clamp density below (g/cm^3, default 0)");
  cmd->add_option("--power-law", a->power_law,
                  "Preset: morgan2003_femoral_neck (default), morgan2003_proximal_tibia, "
                  "morgan2003_vertebra, morgan2003_greater_trochanter, morgan2003_pooled");
  cmd->add_option("--law", a->law, "Custom E = a + b rho^c as a,b,c (MPa, g/cm^3)")
      ->excludes("--power-law");
  cmd->add_option("--min-modulus", a->min_modulus, "Clamp modulus below (MPa, default 1)");
  cmd->add_option("--binning", a->binning,
                  "equal_width (default), equal_count, boundaries, gap, homogeneous");
  cmd->add_option("--bins", a->bins, "Number of bins (equal_width, equal_count; default 10)");
  cmd->add_option("--boundaries", a->boundaries, "Bin limits in MPa, increasing: b1,b2,...");
  cmd->add_option("--gap", a->gap, "Gap value in MPa (gap binning, default 100)");
  cmd->add_option("--bin-modulus", a->bin_modulus, "A bin's modulus: mean (default) or max");
  cmd->add_option("--homogeneous-modulus", a->homogeneous_modulus,
                  "Homogeneous binning: this modulus (MPa) instead of the mean");
  cmd->add_option("--poisson", a->poisson, "Poisson's ratio of every material (default 0.3)");
  cmd->add_option("--poisson-ratios", a->poisson_ratios, "One Poisson's ratio per material");
  cmd->add_flag("--density", a->density, "Write *DENSITY (tonne/mm^3) for each material");
  cmd->add_option("--metal-threshold", a->metal_threshold,
                  "Warn about voxels above this HU inside elements (default 3000)");
  cmd->add_option("--part-name", a->part_name, "Name of the part in .inp / .feb (default bone)");
  add_common_flags(*cmd, a->flags);
  cmd->callback([a] { run_materials(*a); });
}

}  // namespace femesh::cli

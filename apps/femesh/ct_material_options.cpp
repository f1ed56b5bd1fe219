// See ct_material_options.hpp.
#include "ct_material_options.hpp"

#include <fstream>

#include "femesh/core/error.hpp"
#include "option_values.hpp"

namespace femesh::cli {

void add_ct_material_options(CLI::App& cmd, CtMaterialArgs& a) {
  cmd.add_option("--image", a.image, "CT: .nii .nii.gz .mha .mhd .nrrd .nhdr or a DICOM folder");
  cmd.add_option("--image-frame", a.image_frame,
                 "Frame of the image file's coordinates: auto (default: NIfTI ras, others lps), "
                 "lps, ras");
  cmd.add_option("--surface-frame", a.surface_frame,
                 "Frame of the mesh's coordinates: lps (default) or ras");
  cmd.add_option("--method", a.method,
                 "voxel_mean, voxel_median, voxel_max, gauss_hu (default), gauss_modulus");
  cmd.add_option("--gauss-points", a.gauss_points, "Gauss points per direction, 1..5 (default 3)");
  cmd.add_option("--alpha", a.alpha, "Calibration rho = alpha + beta HU: alpha (g/cm^3)");
  cmd.add_option("--beta", a.beta, "Calibration: beta (g/cm^3 per HU)");
  cmd.add_option("--min-density", a.min_density, "Clamp density below (g/cm^3, default 0)");
  cmd.add_option("--power-law", a.power_law,
                 "Preset: morgan2003_femoral_neck (default), morgan2003_proximal_tibia, "
                 "morgan2003_vertebra, morgan2003_greater_trochanter, morgan2003_pooled");
  cmd.add_option("--law", a.law, "Custom E = a + b rho^c as a,b,c (MPa, g/cm^3)")
      ->excludes("--power-law");
  cmd.add_option("--min-modulus", a.min_modulus, "Clamp modulus below (MPa, default 1)");
  cmd.add_option("--binning", a.binning,
                 "equal_width (default), equal_count, boundaries, gap, homogeneous");
  cmd.add_option("--bins", a.bins, "Number of bins (equal_width, equal_count; default 10)");
  cmd.add_option("--boundaries", a.boundaries, "Bin limits in MPa, increasing: b1,b2,...");
  cmd.add_option("--gap", a.gap, "Gap value in MPa (gap binning, default 100)");
  cmd.add_option("--bin-modulus", a.bin_modulus, "A bin's modulus: mean (default) or max");
  cmd.add_option("--homogeneous-modulus", a.homogeneous_modulus,
                 "Homogeneous binning: this modulus (MPa) instead of the mean");
  cmd.add_option("--poisson", a.poisson, "Poisson's ratio of every material (default 0.3)");
  cmd.add_option("--poisson-ratios", a.poisson_ratios, "One Poisson's ratio per material");
  cmd.add_flag("--density", a.density, "Write *DENSITY (tonne/mm^3) for each material");
  cmd.add_flag("--no-density", a.no_density, "Do not write *DENSITY (undoes an earlier --density)")
      ->excludes("--density");
  cmd.add_option("--metal-threshold", a.metal_threshold,
                 "Warn about voxels above this HU inside elements (default 3000)");
}

nlohmann::json merge_ct_material_options(nlohmann::json j, const CtMaterialArgs& a) {
  if (!j.is_object()) j = nlohmann::json::object();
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
  if (a.no_density) j["density"] = false;
  if (!std::isnan(a.metal_threshold)) j["metal_threshold"] = a.metal_threshold;
  if (!j.contains("image")) throw InputError("--image", "is required (a CT image or DICOM folder)");
  if (!j.contains("calibration")) {
    throw InputError("--alpha",
                     "the density calibration rho = alpha + beta * HU is required "
                     "(--alpha, --beta from your phantom)");
  }
  return j;
}

nlohmann::json read_ct_settings_file(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file, "cannot open the settings file");
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(file, std::string("not valid JSON: ") + e.what());
  }
  return j.is_object() && j.contains("materials") ? j["materials"] : j;
}

}  // namespace femesh::cli

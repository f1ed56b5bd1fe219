// The CT-material options that `femesh materials` and `femesh project
// materials` share: one registration, one merge onto a settings object.
//
// merge_ct_material_options(base, args) returns `base` (a "materials" object,
// image/ct_materials_json.hpp, possibly empty) with each option given on the
// command line written over it; options not given leave base's keys alone.
// read_ct_settings_file reads the --settings file both take.
#pragma once

#include <CLI/CLI.hpp>
#include <cmath>
#include <nlohmann/json.hpp>
#include <string>

namespace femesh::cli {

struct CtMaterialArgs {
  // Overrides of the settings (empty / NaN / 0: not given).
  std::string image, image_frame, surface_frame, method, power_law, law, binning, boundaries,
      bin_modulus, poisson_ratios;
  double alpha = NAN, beta = NAN, min_density = NAN, min_modulus = NAN, gap = NAN,
         homogeneous_modulus = NAN, poisson = NAN, metal_threshold = NAN;
  int gauss_points = 0, bins = 0;
  bool density = false, no_density = false;
};

void add_ct_material_options(CLI::App& cmd, CtMaterialArgs& a);

nlohmann::json merge_ct_material_options(nlohmann::json base, const CtMaterialArgs& a);

// The "materials" object of a --settings file: the file's top level, or its
// "materials" key (so a project file works too). Errors name the file.
nlohmann::json read_ct_settings_file(const std::string& file);

}  // namespace femesh::cli

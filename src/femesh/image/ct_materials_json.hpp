// The settings of CT materials as one value, and as the project file's
// "materials" object.
//
// JSON (every key optional except "image" and "calibration"; unknown keys are
// refused, naming them and the valid ones):
//   {
//     "image": "ct.nii.gz",              image file or DICOM folder (relative:
//                                        to the project file's directory)
//     "image_frame": "auto"|"lps"|"ras", frame of the image file's coordinates
//                                        (auto: the format's convention)
//     "surface_frame": "lps"|"ras",      frame of the mesh / surface (default lps)
//     "method": "gauss_hu",              sample_elements.hpp's methods
//     "gauss_points": 3,
//     "calibration": {"alpha": 0.0, "beta": 0.0008, "min_density": 0.0},
//     "power_law": "morgan2003_femoral_neck"
//                  or {"a": 0, "b": 6850, "c": 1.49},
//     "min_modulus": 1.0,                MPa
//     "binning": {"method": "equal_width", "num_bins": 10, "boundaries": [...],
//                 "gap": 100, "bin_modulus": "mean"|"max",
//                 "homogeneous_modulus": 17000},
//     "poisson_ratio": 0.3, "poisson_ratios": [...],
//     "density": false,                  write *DENSITY (tonne/mm^3)
//     "metal_threshold": 3000            HU
//   }
// from_json throws InputError whose where is "<where>#/<pointer>" (e.g.
// "bone.femesh.json#/materials/calibration/beta"). to_json writes every key;
// from_json(to_json(s)) == s.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "femesh/image/density_modulus.hpp"
#include "femesh/image/image_frame.hpp"
#include "femesh/image/material_bins.hpp"
#include "femesh/image/sample_elements.hpp"

namespace femesh {

struct CtMaterialSettings {
  std::string image;                 // path as given
  std::optional<Frame> image_frame;  // none: auto
  Frame surface_frame = Frame::lps;
  SamplingOptions sampling;  // sampling.mesh_frame mirrors surface_frame
  DensityModulus density_modulus;
  std::string power_law_name;  // a preset's name, or empty for custom a, b, c
  BinningOptions binning;
  bool density = false;
};

nlohmann::json to_json(const CtMaterialSettings& s);

// `where` names the file; `pointer` the object's JSON pointer ("/materials").
CtMaterialSettings ct_material_settings_from_json(const nlohmann::json& j, const std::string& where,
                                                  const std::string& pointer = "");

}  // namespace femesh

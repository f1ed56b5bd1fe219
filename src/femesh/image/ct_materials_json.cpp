// CT material settings as JSON; see ct_materials_json.hpp.
#include "femesh/image/ct_materials_json.hpp"

#include <set>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

using nlohmann::json;

struct Reader {
  const json& j;
  std::string where;  // "file#/pointer"

  std::string at(const std::string& key) const { return where + "/" + key; }

  void only(const std::set<std::string>& keys) const {
    if (!j.is_object()) throw InputError(where, "must be an object");
    for (const auto& [k, v] : j.items()) {
      if (keys.count(k) == 0) {
        std::string valid;
        for (const std::string& s : keys) valid += (valid.empty() ? "" : ", ") + s;
        throw InputError(at(k), "unknown key (valid: " + valid + ")");
      }
    }
  }
  bool has(const std::string& key) const { return j.contains(key); }
  double number(const std::string& key, double fallback) const {
    if (!has(key)) return fallback;
    if (!j[key].is_number()) throw InputError(at(key), "must be a number");
    return j[key].get<double>();
  }
  int integer(const std::string& key, int fallback) const {
    if (!has(key)) return fallback;
    if (!j[key].is_number_integer()) throw InputError(at(key), "must be an integer");
    return j[key].get<int>();
  }
  bool boolean(const std::string& key, bool fallback) const {
    if (!has(key)) return fallback;
    if (!j[key].is_boolean()) throw InputError(at(key), "must be true or false");
    return j[key].get<bool>();
  }
  std::string text(const std::string& key, const std::string& fallback) const {
    if (!has(key)) return fallback;
    if (!j[key].is_string()) throw InputError(at(key), "must be a string");
    return j[key].get<std::string>();
  }
  std::vector<double> numbers(const std::string& key) const {
    if (!has(key)) return {};
    if (!j[key].is_array()) throw InputError(at(key), "must be an array of numbers");
    std::vector<double> out;
    for (const json& v : j[key]) {
      if (!v.is_number()) throw InputError(at(key), "must be an array of numbers");
      out.push_back(v.get<double>());
    }
    return out;
  }
  Reader child(const std::string& key) const { return {j[key], at(key)}; }
};

}  // namespace

json to_json(const CtMaterialSettings& s) {
  const DensityModulus& dm = s.density_modulus;
  json law = s.power_law_name.empty() ? json{{"a", dm.law.a}, {"b", dm.law.b}, {"c", dm.law.c}}
                                      : json(s.power_law_name);
  json binning{{"method", binning_method_name(s.binning.method)},
               {"num_bins", s.binning.num_bins},
               {"boundaries", s.binning.boundaries},
               {"gap", s.binning.gap},
               {"bin_modulus", s.binning.bin_modulus == BinModulus::mean ? "mean" : "max"}};
  if (s.binning.homogeneous_modulus)
    binning["homogeneous_modulus"] = *s.binning.homogeneous_modulus;
  return json{{"image", s.image},
              {"image_frame", s.image_frame ? std::string(frame_name(*s.image_frame)) : "auto"},
              {"surface_frame", frame_name(s.surface_frame)},
              {"method", sampling_method_name(s.sampling.method)},
              {"gauss_points", s.sampling.gauss_points},
              {"calibration",
               {{"alpha", dm.calibration.alpha},
                {"beta", dm.calibration.beta},
                {"min_density", dm.calibration.min_density}}},
              {"power_law", law},
              {"min_modulus", dm.law.min_modulus},
              {"binning", binning},
              {"poisson_ratio", s.binning.poisson_ratio},
              {"poisson_ratios", s.binning.poisson_ratios},
              {"density", s.density},
              {"metal_threshold", s.sampling.metal_threshold}};
}

CtMaterialSettings ct_material_settings_from_json(const json& j, const std::string& where,
                                                  const std::string& pointer) {
  const Reader r{j, where + "#" + pointer};
  r.only({"image", "image_frame", "surface_frame", "method", "gauss_points", "calibration",
          "power_law", "min_modulus", "binning", "poisson_ratio", "poisson_ratios", "density",
          "metal_threshold"});
  CtMaterialSettings s;
  if (!r.has("image")) throw InputError(r.at("image"), "is required (a CT image or DICOM folder)");
  s.image = r.text("image", "");
  const std::string image_frame = r.text("image_frame", "auto");
  if (image_frame != "auto") s.image_frame = parse_frame(image_frame, r.at("image_frame"));
  s.surface_frame = parse_frame(r.text("surface_frame", "lps"), r.at("surface_frame"));
  s.sampling.mesh_frame = s.surface_frame;
  s.sampling.method = parse_sampling_method(r.text("method", "gauss_hu"), r.at("method"));
  s.sampling.gauss_points = r.integer("gauss_points", 3);
  if (s.sampling.gauss_points < 1 || s.sampling.gauss_points > 5) {
    throw InputError(r.at("gauss_points"), "must be 1..5");
  }
  s.sampling.metal_threshold = r.number("metal_threshold", 3000.0);

  if (!r.has("calibration")) {
    throw InputError(r.at("calibration"),
                     "is required: {\"alpha\": ..., \"beta\": ...} from your density phantom");
  }
  const Reader cal = r.child("calibration");
  cal.only({"alpha", "beta", "min_density"});
  DensityModulus& dm = s.density_modulus;
  dm.calibration.alpha = cal.number("alpha", dm.calibration.alpha);
  dm.calibration.beta = cal.number("beta", dm.calibration.beta);
  dm.calibration.min_density = cal.number("min_density", 0.0);

  if (r.has("power_law") && j["power_law"].is_string()) {
    s.power_law_name = j["power_law"].get<std::string>();
    dm.law = power_law_preset(s.power_law_name, r.at("power_law"));
  } else if (r.has("power_law")) {
    const Reader law = r.child("power_law");
    law.only({"a", "b", "c"});
    dm.law.a = law.number("a", 0.0);
    dm.law.b = law.number("b", dm.law.b);
    dm.law.c = law.number("c", dm.law.c);
  } else {
    s.power_law_name = "morgan2003_femoral_neck";
    dm.law = power_law_preset(s.power_law_name, r.at("power_law"));
  }
  dm.law.min_modulus = r.number("min_modulus", 1.0);
  // Field names of check() are the leaf keys: map them to their pointers.
  try {
    dm.check("");
  } catch (const InputError& e) {
    const std::string& f = e.where();
    const std::string ptr = (f == "alpha" || f == "beta" || f == "min_density")
                                ? r.at("calibration/" + f)
                            : f == "min_modulus" ? r.at(f)
                                                 : r.at("power_law/" + f);
    throw InputError(ptr, e.reason());
  }

  if (r.has("binning")) {
    const Reader b = r.child("binning");
    b.only({"method", "num_bins", "boundaries", "gap", "bin_modulus", "homogeneous_modulus"});
    s.binning.method = parse_binning_method(b.text("method", "equal_width"), b.at("method"));
    s.binning.num_bins = b.integer("num_bins", 10);
    if (s.binning.num_bins < 1) throw InputError(b.at("num_bins"), "must be >= 1");
    s.binning.boundaries = b.numbers("boundaries");
    s.binning.gap = b.number("gap", 100.0);
    const std::string bm = b.text("bin_modulus", "mean");
    if (bm != "mean" && bm != "max") throw InputError(b.at("bin_modulus"), "must be mean or max");
    s.binning.bin_modulus = bm == "mean" ? BinModulus::mean : BinModulus::max;
    if (b.has("homogeneous_modulus"))
      s.binning.homogeneous_modulus = b.number("homogeneous_modulus", 0);
    if (s.binning.method == BinningMethod::boundaries && s.binning.boundaries.empty()) {
      throw InputError(b.at("boundaries"), "required by the boundaries method (MPa)");
    }
  }
  s.binning.poisson_ratio = r.number("poisson_ratio", 0.3);
  if (!(s.binning.poisson_ratio > -1 && s.binning.poisson_ratio < 0.5)) {
    throw InputError(r.at("poisson_ratio"), "must lie in (-1, 0.5)");
  }
  s.binning.poisson_ratios = r.numbers("poisson_ratios");
  s.density = r.boolean("density", false);
  return s;
}

}  // namespace femesh

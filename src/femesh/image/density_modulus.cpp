// Calibration and power-law presets; see density_modulus.hpp.
#include "femesh/image/density_modulus.hpp"

#include "femesh/core/error.hpp"

namespace femesh {

void DensityModulus::check(const std::string& where) const {
  auto field = [&](const char* name) { return where.empty() ? std::string(name) : where + name; };
  if (!std::isfinite(calibration.alpha)) {
    throw InputError(field("alpha"),
                     "the density calibration rho = alpha + beta * HU needs alpha (g/cm^3, from "
                     "a phantom)");
  }
  if (!std::isfinite(calibration.beta)) {
    throw InputError(field("beta"),
                     "the density calibration rho = alpha + beta * HU needs beta (g/cm^3 per HU, "
                     "from a phantom)");
  }
  if (!std::isfinite(calibration.min_density) || calibration.min_density < 0) {
    throw InputError(field("min_density"), "must be a number >= 0 (g/cm^3)");
  }
  if (!std::isfinite(law.a)) throw InputError(field("a"), "must be a number (MPa)");
  if (!(law.b > 0) || !std::isfinite(law.b)) throw InputError(field("b"), "must be > 0 (MPa)");
  if (!(law.c >= 0) || !std::isfinite(law.c)) throw InputError(field("c"), "must be >= 0");
  if (!(law.min_modulus > 0) || !std::isfinite(law.min_modulus)) {
    throw InputError(field("min_modulus"), "must be > 0 (MPa): every material needs E > 0");
  }
}

const std::vector<PowerLawPreset>& power_law_presets() {
  static const std::vector<PowerLawPreset> presets = {
      {"morgan2003_femoral_neck", {0.0, 6850.0, 1.49, 1.0}, "Morgan et al. 2003, femoral neck"},
      {"morgan2003_proximal_tibia",
       {0.0, 15490.0, 1.93, 1.0},
       "Morgan et al. 2003, proximal tibia"},
      {"morgan2003_vertebra", {0.0, 4730.0, 1.56, 1.0}, "Morgan et al. 2003, vertebra"},
      {"morgan2003_greater_trochanter",
       {0.0, 15010.0, 2.18, 1.0},
       "Morgan et al. 2003, greater trochanter"},
      {"morgan2003_pooled", {0.0, 8920.0, 1.83, 1.0}, "Morgan et al. 2003, all sites pooled"},
  };
  return presets;
}

PowerLaw power_law_preset(std::string_view name, const std::string& where) {
  std::string valid;
  for (const PowerLawPreset& p : power_law_presets()) {
    if (p.name == name) return p.law;
    valid += (valid.empty() ? "" : ", ") + std::string(p.name);
  }
  throw InputError(where,
                   "unknown power-law preset '" + std::string(name) + "' (valid: " + valid + ")");
}

}  // namespace femesh

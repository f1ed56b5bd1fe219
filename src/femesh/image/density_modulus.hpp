// From Hounsfield units to density to Young's modulus.
//
// Calibration (from a phantom scanned with the subject; femesh has no default:
// a wrong calibration silently scales every modulus):
//   rho = max(min_density, alpha + beta * HU)        apparent density, g/cm^3
// Power law (an empirical density-modulus relationship):
//   E = max(min_modulus, a + b * rho^c)              MPa (rho in g/cm^3)
// Named presets (power_law_preset), all with a = 0, E in MPa, rho the
// apparent density in g/cm^3, from Morgan, Bayraktar & Keaveny, J Biomech
// 36 (2003) 897-904, on-axis trabecular cores:
//   morgan2003_femoral_neck         E = 6850  rho^1.49
//   morgan2003_proximal_tibia       E = 15490 rho^1.93
//   morgan2003_vertebra             E = 4730  rho^1.56
//   morgan2003_greater_trochanter   E = 15010 rho^2.18
//   morgan2003_pooled               E = 8920  rho^1.83
// Errors: check() throws InputError naming the field ("alpha", "c", ...) for
// a missing (NaN) calibration, a negative exponent, b <= 0 or a non-positive
// minimum modulus; power_law_preset throws naming the preset and listing the
// valid names.
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

namespace femesh {

struct DensityCalibration {
  double alpha = std::numeric_limits<double>::quiet_NaN();  // g/cm^3, required
  double beta = std::numeric_limits<double>::quiet_NaN();   // g/cm^3 per HU, required
  double min_density = 0.0;                                 // g/cm^3, the clamp
};

struct PowerLaw {
  double a = 0.0;     // MPa
  double b = 6850.0;  // MPa / (g/cm^3)^c
  double c = 1.49;
  double min_modulus = 1.0;  // MPa, the clamp (> 0: every material needs E > 0)
};

struct DensityModulus {
  DensityCalibration calibration;
  PowerLaw law;

  double density(double hu) const {
    return std::max(calibration.min_density, calibration.alpha + calibration.beta * hu);
  }
  double modulus_of_density(double rho) const {
    return std::max(law.min_modulus, law.a + law.b * std::pow(std::max(rho, 0.0), law.c));
  }
  double modulus(double hu) const { return modulus_of_density(density(hu)); }

  // Throws InputError naming `where` + the field for unusable parameters.
  void check(const std::string& where) const;
};

struct PowerLawPreset {
  std::string_view name;
  PowerLaw law;
  std::string_view source;
};

const std::vector<PowerLawPreset>& power_law_presets();

// The preset's law (min_modulus 1 MPa); throws InputError naming `where`.
PowerLaw power_law_preset(std::string_view name, const std::string& where);

}  // namespace femesh

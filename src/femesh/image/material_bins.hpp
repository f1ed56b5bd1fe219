// Grouping elements into a few materials by their modulus.
//
// BinningMethod:
//   equal_width   num_bins bins of equal width over [min E, max E]; the top
//                 bin includes max E
//   equal_count   num_bins bins holding about as many elements each: the
//                 lower limits are the E of ranks 0, n/N, 2n/N, ...; equal
//                 moduli always share a bin (so counts may differ)
//   boundaries    explicit increasing limits b1 < ... < bm give m + 1 bins
//                 E < b1, b1 <= E < b2, ..., bm <= E (IA-FEMesh's
//                 "E2 <= E < E1", "E1 <= E <= Emax" read from below)
//   gap           Bonemat's grouping: elements sorted by E; a new material
//                 starts where E exceeds the current material's smallest E by
//                 more than `gap` (MPa)
//   homogeneous   one material for every element (its modulus the mean or
//                 the maximum, or homogeneous_modulus when set)
// Each material's modulus is the mean (BinModulus::mean) or the maximum of
// its elements' E; its density the mean of their density. Empty bins are
// dropped; materials are numbered 0.. by increasing modulus.
// Poisson's ratio: poisson_ratios[k] for material k when given (as many as
// the materials), else poisson_ratio for all.
//
// Errors (InputError naming the option field): num_bins < 1, boundaries not
// strictly increasing or empty, gap <= 0, a Poisson's ratio outside
// (-1, 0.5), a poisson_ratios list whose length is not the number of materials.
// Cost: O(#H log #H) (one sort for equal_count and gap), O(#H) otherwise.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

enum class BinningMethod { equal_width, equal_count, boundaries, gap, homogeneous };
enum class BinModulus { mean, max };

std::string_view binning_method_name(BinningMethod m);
BinningMethod parse_binning_method(std::string_view text, const std::string& where);

struct BinningOptions {
  BinningMethod method = BinningMethod::equal_width;
  int num_bins = 10;               // equal_width, equal_count
  std::vector<double> boundaries;  // boundaries: MPa, strictly increasing
  double gap = 100.0;              // gap: MPa
  BinModulus bin_modulus = BinModulus::mean;
  std::optional<double> homogeneous_modulus;  // homogeneous: MPa, else from the elements
  double poisson_ratio = 0.3;
  std::vector<double> poisson_ratios;  // one per material, or empty
};

struct MaterialBin {
  double lo = 0, hi = 0;  // the smallest and largest E of its elements, MPa
  double modulus = 0;     // MPa
  double density = 0;     // mean density of its elements, g/cm^3
  double poisson_ratio = 0.3;
  Index num_elements = 0;
};

struct MaterialBins {
  std::vector<MaterialBin> bins;          // by increasing modulus
  std::vector<std::int32_t> element_bin;  // #H, the material of each element
};

// modulus and density have #H entries each (density may be empty: zeros).
MaterialBins bin_materials(std::span<const double> modulus, std::span<const double> density,
                           const BinningOptions& options);

}  // namespace femesh

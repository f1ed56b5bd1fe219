// Putting CT material bins into an FE model (model/fe_model.hpp).
//
// assign_ct_materials(model, part, element_bin, bins, options) replaces the
// sections of part `part` by one per material bin k (k = 0.. by increasing
// modulus), each with
//   an element set   "<part name>_ct<k>"   (the part's elements in bin k),
//   a material       "<part name>_ct<k>_mat": E = bins[k].modulus,
//                    nu = bins[k].poisson_ratio and, when options.density,
//                    density = bins[k].density * options.density_scale
//                    (default 1e-9: g/cm^3 to tonne/mm^3, for N-mm-MPa models),
//   a section        of that set and material.
// Sections whose element set lies wholly inside the part are removed (their
// sets stay: loads may use them). Bins without elements get nothing.
// Input: element_bin has part.num_elements entries (local element order).
// Errors (InputError): a bad part index, a size mismatch, a bin id out of
// range, a name already used by another set or material of the model.
// Cost: O(#elements of the part + #sets).
#pragma once

#include <cstdint>
#include <span>

#include "femesh/image/material_bins.hpp"
#include "femesh/model/fe_model.hpp"

namespace femesh {

struct CtSectionOptions {
  bool density = false;         // write *DENSITY
  double density_scale = 1e-9;  // g/cm^3 -> model units (tonne/mm^3)
};

void assign_ct_materials(FeModel& model, size_t part, std::span<const std::int32_t> element_bin,
                         const std::vector<MaterialBin>& bins,
                         const CtSectionOptions& options = {});

}  // namespace femesh

// Density and modulus laws, binning, the JSON settings and FE model sections.
#include <gtest/gtest.h>

#include "femesh/core/error.hpp"
#include "femesh/image/ct_materials_json.hpp"
#include "femesh/image/density_modulus.hpp"
#include "femesh/image/material_bins.hpp"
#include "femesh/model/ct_material_sections.hpp"

namespace femesh {
namespace {

TEST(DensityModulus, CalibrationPowerLawAndClamps) {
  DensityModulus dm;
  dm.calibration = {.alpha = 0.1, .beta = 0.001, .min_density = 0.05};
  dm.law = power_law_preset("morgan2003_proximal_tibia", "power_law");
  EXPECT_DOUBLE_EQ(dm.density(900), 1.0);
  EXPECT_DOUBLE_EQ(dm.modulus(900), 15490.0);
  EXPECT_DOUBLE_EQ(dm.density(-1000), 0.05);  // clamped
  EXPECT_NEAR(dm.modulus(-1000), 15490.0 * std::pow(0.05, 1.93), 1e-9);
  dm.law.min_modulus = 100;
  EXPECT_DOUBLE_EQ(dm.modulus(-1000), 100.0);
  EXPECT_NO_THROW(dm.check(""));
  DensityModulus missing;
  try {
    missing.check("materials/");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "materials/alpha");
  }
  EXPECT_THROW(power_law_preset("morgan", "power_law"), InputError);
  EXPECT_EQ(power_law_presets().size(), 5u);
  EXPECT_DOUBLE_EQ(power_law_preset("morgan2003_greater_trochanter", "").c, 2.18);
}

TEST(MaterialBins, EqualWidthEqualCountGapHomogeneous) {
  const std::vector<double> e = {100, 110, 500, 510, 520, 900, 1000, 1000};
  const std::vector<double> rho = {1, 1, 2, 2, 2, 3, 4, 4};
  const MaterialBins w =
      bin_materials(e, rho, {.method = BinningMethod::equal_width, .num_bins = 3});
  // Width 300: [100, 400) [400, 700) [700, 1000].
  ASSERT_EQ(w.bins.size(), 3u);
  EXPECT_EQ(w.element_bin, (std::vector<std::int32_t>{0, 0, 1, 1, 1, 2, 2, 2}));
  EXPECT_DOUBLE_EQ(w.bins[0].modulus, 105);
  EXPECT_DOUBLE_EQ(w.bins[2].density, 11.0 / 3);
  const MaterialBins wmax = bin_materials(
      e, rho,
      {.method = BinningMethod::equal_width, .num_bins = 3, .bin_modulus = BinModulus::max});
  EXPECT_DOUBLE_EQ(wmax.bins[1].modulus, 520);
  // Empty bins are dropped: 10 bins over [100, 1000] with these values.
  const MaterialBins w10 =
      bin_materials(e, rho, {.method = BinningMethod::equal_width, .num_bins = 10});
  EXPECT_EQ(w10.bins.size(), 4u);
  const MaterialBins c =
      bin_materials(e, rho, {.method = BinningMethod::equal_count, .num_bins = 4});
  // Limits at ranks 2, 4, 6: 500, 520, 1000; the two 1000s stay together.
  EXPECT_EQ(c.element_bin, (std::vector<std::int32_t>{0, 0, 1, 1, 2, 2, 3, 3}));
  const MaterialBins g = bin_materials(e, rho, {.method = BinningMethod::gap, .gap = 50});
  EXPECT_EQ(g.element_bin, (std::vector<std::int32_t>{0, 0, 1, 1, 1, 2, 3, 3}));
  const MaterialBins h = bin_materials(e, rho, {.method = BinningMethod::homogeneous});
  ASSERT_EQ(h.bins.size(), 1u);
  EXPECT_DOUBLE_EQ(h.bins[0].modulus, 580.0);
  const MaterialBins b = bin_materials(e, rho,
                                       {.method = BinningMethod::boundaries,
                                        .boundaries = {500, 1000},
                                        .poisson_ratios = {0.2, 0.3, 0.35}});
  EXPECT_EQ(b.element_bin, (std::vector<std::int32_t>{0, 0, 1, 1, 1, 1, 2, 2}));
  EXPECT_DOUBLE_EQ(b.bins[2].poisson_ratio, 0.35);
  EXPECT_THROW(bin_materials(e, rho, {.method = BinningMethod::boundaries, .boundaries = {5, 5}}),
               InputError);
  EXPECT_THROW(bin_materials(e, rho, {.poisson_ratio = 0.5}), InputError);
  EXPECT_THROW(bin_materials(e, rho, {.num_bins = 3, .poisson_ratios = {0.3}}), InputError);
}

TEST(CtMaterialSettings, JsonRoundTripAndErrorsNameTheField) {
  const nlohmann::json j = {{"image", "ct.nii.gz"},
                            {"image_frame", "ras"},
                            {"method", "voxel_median"},
                            {"calibration", {{"alpha", 0.01}, {"beta", 0.0009}}},
                            {"power_law", {{"a", 10}, {"b", 6000}, {"c", 1.6}}},
                            {"binning", {{"method", "gap"}, {"gap", 250}}},
                            {"poisson_ratio", 0.28},
                            {"density", true}};
  const CtMaterialSettings s = ct_material_settings_from_json(j, "p.femesh.json", "/materials");
  EXPECT_EQ(s.sampling.method, SamplingMethod::voxel_median);
  EXPECT_EQ(s.image_frame, Frame::ras);
  EXPECT_DOUBLE_EQ(s.density_modulus.law.b, 6000);
  EXPECT_EQ(s.binning.method, BinningMethod::gap);
  const CtMaterialSettings again =
      ct_material_settings_from_json(to_json(s), "p.femesh.json", "/materials");
  EXPECT_EQ(to_json(again), to_json(s));

  auto error_of = [](nlohmann::json bad) {
    try {
      ct_material_settings_from_json(bad, "p.femesh.json", "/materials");
    } catch (const InputError& e) {
      return e.where();
    }
    return std::string("no error");
  };
  nlohmann::json bad = j;
  bad["calibration"].erase("beta");
  EXPECT_EQ(error_of(bad), "p.femesh.json#/materials/calibration/beta");
  bad = j;
  bad["binning"]["methd"] = 1;
  EXPECT_EQ(error_of(bad), "p.femesh.json#/materials/binning/methd");
  bad = j;
  bad["power_law"] = "nope";
  EXPECT_EQ(error_of(bad), "p.femesh.json#/materials/power_law");
  bad = j;
  bad.erase("calibration");
  EXPECT_EQ(error_of(bad), "p.femesh.json#/materials/calibration");
}

TEST(CtMaterialSections, OneSetMaterialAndSectionPerBin) {
  FeModel model;
  model.parts.push_back({.name = "femur", .first_element = 0, .num_elements = 4});
  model.parts.push_back({.name = "implant", .first_element = 4, .num_elements = 2});
  model.element_sets = {{"femur_all", {0, 1, 2, 3}}, {"implant_all", {4, 5}}};
  model.materials = {{"bone", 17000, 0.3, std::nullopt}, {"steel", 200000, 0.3, std::nullopt}};
  model.sections = {{"femur_all", "bone"}, {"implant_all", "steel"}};
  std::vector<MaterialBin> bins(3);
  bins[0] = {.modulus = 500, .density = 0.4, .poisson_ratio = 0.3, .num_elements = 2};
  bins[1] = {.modulus = 9000, .density = 1.2, .poisson_ratio = 0.3, .num_elements = 0};
  bins[2] = {.modulus = 15000, .density = 1.7, .poisson_ratio = 0.32, .num_elements = 2};
  const std::vector<std::int32_t> element_bin = {2, 0, 0, 2};
  assign_ct_materials(model, 0, element_bin, bins, {.density = true});
  ASSERT_EQ(model.sections.size(), 3u);  // the implant's, then bins 0 and 2
  EXPECT_EQ(model.sections[0].element_set, "implant_all");
  EXPECT_EQ(model.sections[1].element_set, "femur_ct0");
  EXPECT_EQ(model.sections[2].material, "femur_ct2_mat");
  const ElementSet& set2 = model.element_sets.back();
  EXPECT_EQ(set2.elements, (std::vector<Index>{0, 3}));
  const ElasticMaterial& m2 = model.materials.back();
  EXPECT_DOUBLE_EQ(m2.youngs_modulus, 15000);
  EXPECT_DOUBLE_EQ(m2.poisson_ratio, 0.32);
  EXPECT_DOUBLE_EQ(*m2.density, 1.7e-9);
  // Every element of the model has exactly one section.
  std::vector<int> sections_of(6, 0);
  for (const SolidSection& s : model.sections)
    for (const ElementSet& set : model.element_sets)
      if (set.name == s.element_set)
        for (Index e : set.elements) ++sections_of[e];
  EXPECT_EQ(sections_of, (std::vector<int>(6, 1)));
  EXPECT_THROW(assign_ct_materials(model, 1, std::vector<std::int32_t>{0}, bins), InputError);
}

}  // namespace
}  // namespace femesh

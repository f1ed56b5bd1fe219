// See ct_materials.hpp.
#include "femesh/image/ct_materials.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace femesh {

CtMaterialsResult compute_ct_materials(const HexMesh& mesh, const CtMaterialSettings& s,
                                       const ImageReadResult& image) {
  CtMaterialsResult r;
  r.image_format = image.format;
  r.image_file_frame = image.file_frame;
  r.image_dims = image.image.dims;
  SamplingOptions sampling = s.sampling;
  sampling.mesh_frame = s.surface_frame;
  r.values = sample_elements(mesh, image.image, s.density_modulus, sampling);
  r.bins = bin_materials(r.values.modulus, r.values.density, s.binning);
  const ElementCtValues& v = r.values;
  if (v.metal.num_voxels > 0) {
    const Bounds& b = v.metal.bounds;
    r.warnings.push_back(fmt::format(
        "{} voxels above {} HU (metal?) in {} elements, up to {} HU, within [{:.4g}, {:.4g}, "
        "{:.4g}] .. [{:.4g}, {:.4g}, {:.4g}] (LPS mm)",
        v.metal.num_voxels, s.sampling.metal_threshold, v.metal.num_elements, v.metal.max_hu,
        b.min[0], b.min[1], b.min[2], b.max[0], b.max[1], b.max[2]));
  }
  if (v.num_fallback > 0) {
    r.warnings.push_back(fmt::format(
        "{} elements contain no voxel centre: their HU is integrated (gauss_hu) instead",
        v.num_fallback));
  }
  return r;
}

nlohmann::json to_json(const CtMaterialsResult& r, const CtMaterialSettings& s) {
  nlohmann::json table = nlohmann::json::array();
  for (size_t b = 0; b < r.bins.bins.size(); ++b) {
    const MaterialBin& m = r.bins.bins[b];
    table.push_back({{"id", b},
                     {"modulus", m.modulus},
                     {"poisson_ratio", m.poisson_ratio},
                     {"density", m.density},
                     {"num_elements", m.num_elements},
                     {"modulus_min", m.lo},
                     {"modulus_max", m.hi}});
  }
  auto range = [](const std::vector<double>& x) {
    if (x.empty()) return nlohmann::json{{"min", 0}, {"mean", 0}, {"max", 0}};
    const auto [lo, hi] = std::minmax_element(x.begin(), x.end());
    double sum = 0;
    for (double y : x) sum += y;
    return nlohmann::json{{"min", *lo}, {"mean", sum / x.size()}, {"max", *hi}};
  };
  const ElementCtValues& v = r.values;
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
           {{"format", r.image_format},
            {"file_frame", frame_name(r.image_file_frame)},
            {"dims", r.image_dims}}},
          {"num_elements", v.hu.size()},
          {"num_fallback", v.num_fallback},
          {"hu", range(v.hu)},
          {"density", range(v.density)},
          {"modulus", range(v.modulus)},
          {"metal", metal},
          {"units", {{"modulus", "MPa"}, {"density", "g/cm^3"}, {"hu", "HU"}}},
          {"materials", table},
          {"warnings", r.warnings}};
}

ReportMaterials report_materials(const CtMaterialsResult& r, const CtMaterialSettings& s,
                                 const std::string& part_name) {
  ReportMaterials out;
  out.source = fmt::format("{}, {}, {}", s.image, sampling_method_name(s.sampling.method),
                           s.power_law_name.empty() ? "custom power law" : s.power_law_name);
  out.modulus = make_histogram(r.values.modulus);
  for (size_t b = 0; b < r.bins.bins.size(); ++b) {
    const MaterialBin& m = r.bins.bins[b];
    out.materials.push_back({fmt::format("{}_ct{}_mat", part_name, b), m.modulus, m.poisson_ratio,
                             m.density, m.num_elements, m.lo, m.hi});
  }
  return out;
}

const ImageReadResult& CtImageCache::get(const std::filesystem::path& path,
                                         std::optional<Frame> file_frame) {
  const std::pair<std::string, int> key{path.lexically_normal().string(),
                                        file_frame ? static_cast<int>(*file_frame) : -1};
  auto it = images_.find(key);
  if (it == images_.end()) {
    it = images_
             .emplace(key, std::make_unique<ImageReadResult>(
                               read_image_with_report(path, {.file_frame = file_frame})))
             .first;
  }
  return *it->second;
}

}  // namespace femesh

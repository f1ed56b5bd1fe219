// One CT-materials job on a hex mesh, as `femesh materials` and `femesh
// project build` both run it: the image (read once, CtImageCache), every
// element sampled (sample_elements.hpp), the moduli grouped into materials
// (material_bins.hpp), and the warnings a user must see (metal, elements that
// hold no voxel centre).
//
// compute_ct_materials(mesh, settings, image) does the work on an image
// already read; CtImageCache reads each (file, frame) once, so the parts of a
// project scanned in one CT share its voxels. to_json gives the summary of
// the --json output and of `-o x.json`: the settings, the image, min / mean /
// max of HU, density and modulus, the metal report and the materials table.
// Errors (InputError): those of read_image (naming the file) and of
// sample_elements (a mesh outside the image, naming both boxes).
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "femesh/image/ct_materials_json.hpp"
#include "femesh/image/material_bins.hpp"
#include "femesh/image/read_image.hpp"
#include "femesh/image/sample_elements.hpp"
#include "femesh/quality/quality_report.hpp"

namespace femesh {

struct CtMaterialsResult {
  std::string image_format;  // "nifti", "metaimage", "nrrd", "dicom"
  Frame image_file_frame = Frame::lps;
  std::array<Index, 3> image_dims{0, 0, 0};
  ElementCtValues values;  // per element of the mesh
  MaterialBins bins;       // bins.element_bin: the material of each element
  std::vector<std::string> warnings;
};

CtMaterialsResult compute_ct_materials(const HexMesh& mesh, const CtMaterialSettings& settings,
                                       const ImageReadResult& image);

// The summary (see above); settings as applied.
nlohmann::json to_json(const CtMaterialsResult& r, const CtMaterialSettings& settings);

// The materials section of a quality report (quality/quality_report.hpp):
// the moduli's histogram and the table, materials named as
// assign_ct_materials names them ("<part>_ct<k>_mat").
ReportMaterials report_materials(const CtMaterialsResult& r, const CtMaterialSettings& settings,
                                 const std::string& part_name);

// Images read once per (path, frame) for the life of the cache.
class CtImageCache {
 public:
  const ImageReadResult& get(const std::filesystem::path& path, std::optional<Frame> file_frame);

 private:
  std::map<std::pair<std::string, int>, std::unique_ptr<ImageReadResult>> images_;
};

}  // namespace femesh

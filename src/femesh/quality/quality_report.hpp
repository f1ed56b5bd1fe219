// Everything `femesh quality` reports about one mesh, as one value.
//
// make_quality_report(file, mesh, quality, topology) gathers the counts, the
// validity verdict, the summary of every metric (min / mean / max, count
// outside Verdict's acceptable range, undefined values), a histogram of each
// metric (quality_histogram.hpp; outliers cut only on a side where the
// metric's normal range is unbounded: an edge ratio of 10^4 is cut, a
// negative scaled Jacobian never) and the worst elements (worst_elements.hpp).
// to_json gives all of it for --json; quality_report_html.hpp renders it as a
// page. The report holds no reference to the mesh.
//
// valid: every element is proven valid (det J > 0 everywhere: hex_quality.hpp)
// and no face is shared by more than two hexes.
// Cost: O(#H) (the histograms sort nothing: nth_element on a copy per metric).
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/quality/check_hex_topology.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "femesh/quality/quality_histogram.hpp"
#include "femesh/quality/worst_elements.hpp"

namespace femesh {

struct QualityReportOptions {
  size_t num_worst = 20;          // elements listed
  bool histograms = true;         // false: leave QualityReport::histograms empty (faster)
  HistogramOptions binning = {};  // of each histogram
};

// One material of the model the report describes (CT materials: one per bin).
struct ReportMaterial {
  std::string name;
  double modulus = 0;  // MPa
  double poisson_ratio = 0;
  double density = 0;  // g/cm^3, 0 unknown
  Index num_elements = 0;
  double modulus_min = 0, modulus_max = 0;  // of its elements, MPa
};

// The materials part of a report, when the elements carry CT moduli
// (image/ct_materials.hpp): the histogram of the element moduli and the
// table of materials.
struct ReportMaterials {
  std::string source;  // e.g. "ct.nii.gz, gauss_hu, morgan2003_femoral_neck"
  Histogram modulus;   // of the elements' moduli, MPa
  std::vector<ReportMaterial> materials;
};

struct QualityReport {
  std::string file;  // as given, for display
  Index num_nodes = 0;
  Index num_hexes = 0;
  Index num_skipped_cells =
      0;  // cells of the file that are not hexahedra (set by the reader's caller)
  bool has_block_ids = false;  // the mesh knew each hex's block
  QualitySummary summary;
  HexTopologyReport topology;
  std::vector<Histogram> histograms;  // by index_of(HexMetric), or empty
  std::vector<WorstElement> worst;
  bool valid = false;
  std::optional<ReportMaterials> materials;  // set by the caller (femesh materials)
};

QualityReport make_quality_report(std::string file, const HexMesh& mesh, const HexQuality& quality,
                                  const HexTopologyReport& topology,
                                  const QualityReportOptions& options = {});

// {"file", "mesh": {"nodes", "hexes", "skipped_cells"}, "valid", "quality"
// (to_json(QualitySummary)), "topology", "worst_elements": [{"element_id",
// "hex", "block" (or null), "centroid": [x, y, z], "scaled_jacobian",
// "min_corner_det", "min_jacobian_bound", "valid"}, ...], "histograms":
// {"<metric>": to_json(Histogram), ...} when computed, "materials": {"source",
// "modulus_histogram", "materials": [{"name", "modulus", "poisson_ratio",
// "density", "num_elements", "modulus_min", "modulus_max"}, ...]} when set}.
nlohmann::json to_json(const QualityReport& r);

}  // namespace femesh

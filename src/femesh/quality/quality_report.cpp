// The quality report of one mesh; see quality_report.hpp.
#include "femesh/quality/quality_report.hpp"

#include <tbb/parallel_for.h>

#include <utility>

namespace femesh {

QualityReport make_quality_report(std::string file, const HexMesh& mesh, const HexQuality& quality,
                                  const HexTopologyReport& topology,
                                  const QualityReportOptions& options) {
  QualityReport r;
  r.file = std::move(file);
  r.num_nodes = mesh.num_nodes();
  r.num_hexes = mesh.num_hexes();
  r.has_block_ids = !mesh.hex_block.empty() && mesh.hex_block.size() == mesh.hexes.size();
  r.summary = summarize_quality(quality);
  r.topology = topology;
  if (options.histograms) {
    r.histograms.resize(kHexMetrics.size());
    tbb::parallel_for(size_t{0}, kHexMetrics.size(), [&](size_t m) {
      // Outliers are cut only on an unbounded side of the metric's normal range.
      HistogramOptions binning = options.binning;
      const MetricRange& normal = kHexMetricInfo[m].normal;
      binning.cut_below = binning.cut_below && normal.lo <= -verdict::kMax;
      binning.cut_above = binning.cut_above && normal.hi >= verdict::kMax;
      r.histograms[m] = make_histogram(quality.values[m], binning);
    });
  }
  r.worst = worst_elements(mesh, quality, options.num_worst);
  r.valid = r.summary.num_invalid == 0 && topology.num_faces_shared_by_more_than_two == 0;
  return r;
}

nlohmann::json to_json(const QualityReport& r) {
  nlohmann::json worst = nlohmann::json::array();
  for (const WorstElement& w : r.worst) {
    worst.push_back({{"element_id", w.element_id},
                     {"hex", w.hex},
                     {"block", w.block ? nlohmann::json(*w.block) : nlohmann::json(nullptr)},
                     {"centroid", {w.centroid[0], w.centroid[1], w.centroid[2]}},
                     {"scaled_jacobian", w.scaled_jacobian},
                     {"min_corner_det", w.min_corner_det},
                     {"min_jacobian_bound", w.min_jacobian_bound},
                     {"valid", w.valid}});
  }
  nlohmann::json j{
      {"file", r.file},
      {"mesh",
       {{"nodes", r.num_nodes}, {"hexes", r.num_hexes}, {"skipped_cells", r.num_skipped_cells}}},
      {"valid", r.valid},
      {"quality", to_json(r.summary)},
      {"topology", to_json(r.topology)},
      {"worst_elements", worst}};
  if (!r.histograms.empty()) {
    nlohmann::json h = nlohmann::json::object();
    for (HexMetric m : kHexMetrics)
      h[std::string(metric_name(m))] = to_json(r.histograms[index_of(m)]);
    j["histograms"] = h;
  }
  if (r.materials) {
    nlohmann::json table = nlohmann::json::array();
    for (const ReportMaterial& m : r.materials->materials) {
      table.push_back({{"name", m.name},
                       {"modulus", m.modulus},
                       {"poisson_ratio", m.poisson_ratio},
                       {"density", m.density},
                       {"num_elements", m.num_elements},
                       {"modulus_min", m.modulus_min},
                       {"modulus_max", m.modulus_max}});
    }
    j["materials"] = {{"source", r.materials->source},
                      {"modulus_histogram", to_json(r.materials->modulus)},
                      {"materials", table}};
  }
  return j;
}

}  // namespace femesh

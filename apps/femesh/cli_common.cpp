#include "cli_common.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

namespace femesh::cli {

void add_common_flags(CLI::App& app, CommonFlags& flags) {
  app.add_flag("--json", flags.json, "Print a machine-readable JSON summary on stdout");
  app.add_flag("-q,--quiet", flags.quiet, "No progress messages on stderr");
}

PhaseLog make_phase_log(const CommonFlags& flags) {
  if (flags.quiet || ::isatty(STDERR_FILENO) == 0) return PhaseLog();
  return PhaseLog([](const std::string& message) { fmt::print(stderr, "femesh: {}\n", message); });
}

void print_warnings(const std::vector<std::string>& warnings) {
  for (const std::string& w : warnings) fmt::print(stderr, "femesh: warning: {}\n", w);
}

nlohmann::json phases_json(const PhaseLog& log) {
  nlohmann::json j = nlohmann::json::object();
  for (const PhaseTime& p : log.phases()) j[p.name] = j.value(p.name, 0.0) + p.seconds;
  j["total"] = log.total_seconds();
  return j;
}

nlohmann::json clean_json(const SurfaceCleanReport& c) {
  return {{"num_input_points", c.num_input_points},
          {"num_input_cells", c.num_input_cells},
          {"num_welded_points", c.num_welded_points},
          {"num_dropped_triangles", c.num_dropped_triangles},
          {"num_split_polygons", c.num_split_polygons},
          {"weld_tolerance", c.weld_tolerance}};
}

std::string quality_table(const QualitySummary& s) {
  std::string out = fmt::format("{:<24}{:>14}{:>14}{:>14}\n", "metric", "min", "mean", "max");
  for (HexMetric m : kHexMetrics) {
    const MetricSummary& v = s[m];
    out += fmt::format("{:<24}{:>14.6g}{:>14.6g}{:>14.6g}\n", metric_name(m), v.min, v.mean, v.max);
  }
  out += fmt::format("{:<24}{:>14.6g}{:>14.6g}{:>14.6g}\n", "min_corner_det", s.min_corner_det.min,
                     s.min_corner_det.mean, s.min_corner_det.max);
  out += fmt::format("hexes {}, invalid (Jacobian <= 0) {}, scaled Jacobian < 0.2: {}\n",
                     s.num_hexes, s.num_nonpositive_jacobian, s.num_scaled_jacobian_below_0_2);
  return out;
}

}  // namespace femesh::cli

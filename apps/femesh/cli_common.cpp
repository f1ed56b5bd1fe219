#include "cli_common.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cstdio>

#include "femesh/mesh/pipeline_stages.hpp"
#include "femesh/quality/quality_format.hpp"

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

nlohmann::json stages_json(const PhaseLog& log) {
  nlohmann::json j = nlohmann::json::array();
  for (const StageTime& t : stage_times(log)) {
    const PipelineStage* s = nullptr;
    for (const PipelineStage& row : pipeline_stages())
      if (row.name == t.name) s = &row;
    nlohmann::json report = nlohmann::json::array();
    if (s != nullptr)
      for (std::string_view r : s->report) report.push_back(r);
    j.push_back({{"stage", t.name},
                 {"seconds", t.seconds},
                 {"runs", t.runs},
                 {"in_table", s != nullptr},
                 {"report", report}});
  }
  return j;
}

std::string stages_line(const PhaseLog& log) {
  std::string out = "time by stage:";
  const std::vector<StageTime> times = stage_times(log);
  for (size_t i = 0; i < times.size(); ++i) {
    const StageTime& t = times[i];
    out += fmt::format("{} {} {:.2f} s", i ? "," : "", t.name, t.seconds);
    if (t.runs > 1) out += fmt::format(" ({} runs)", t.runs);
  }
  return out + "\n";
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
  // One line per metric: min / mean / max, Verdict's acceptable range and how
  // many hexes fall outside it (undefined 1e30 values show as infinity).
  constexpr const char* kRow = "{:<22}{:>11}{:>11}{:>11}  {:<13}{:>9}\n";
  std::string out = fmt::format(kRow, "metric", "min", "mean", "max", "acceptable", "outside");
  auto row = [&](std::string_view name, const MetricSummary& v, const HexMetricInfo* info) {
    const bool ranged = info != nullptr && info->has_acceptable;
    out += fmt::format(kRow, name, format_quality_number(v.min), format_quality_number(v.mean),
                       format_quality_number(v.max), ranged ? format_range(info->acceptable) : "-",
                       ranged ? std::to_string(v.num_outside_acceptable) : "-");
  };
  for (const HexMetricInfo& info : kHexMetricInfo) row(info.name, s[info.metric], &info);
  row("min_corner_det", s.min_corner_det, nullptr);
  row("min_jacobian_bound", s.min_jacobian_bound, nullptr);
  out += fmt::format(
      "hexes {}, invalid {} (Jacobian <= 0 at a corner {}, not proven positive inside {}), "
      "scaled Jacobian < 0.2: {}\n",
      s.num_hexes, s.num_invalid, s.num_invalid_at_corners,
      s.num_invalid - s.num_invalid_at_corners, s.num_scaled_jacobian_below_0_2);
  return out;
}

std::string optimize_line(const OptimizeSummary& o) {
  if (!o.ran) return "";
  const char* released = o.vertices_released   ? ", feature edges and vertices released"
                         : o.features_released ? ", feature edges released"
                                               : "";
  return fmt::format(
      "optimized: invalid {} -> {}, min scaled Jacobian {:.3f} -> {:.3f} ({:.2f} s{})\n",
      o.invalid_before(), o.invalid_after(), o.features_fixed.min_scaled_jacobian_before,
      o.last().min_scaled_jacobian_after, o.seconds(), released);
}

std::string boundary_layer_line(const BoundaryLayerReport& r) {
  if (!r.inserted) return "";
  std::string out = fmt::format("boundary layer: {} hexes, {} nodes added\n", r.hexes, r.nodes);
  if (r.optimize.ran) out += "  then " + optimize_line(r.optimize);
  if (r.guarded.sweeps > 0) {
    out += fmt::format(
        "  then guarded smoothing: min scaled Jacobian {:.3f} -> {:.3f} ({} moves)\n",
        r.guarded.min_scaled_jacobian_before, r.guarded.min_scaled_jacobian_after, r.guarded.moves);
  }
  if (r.retry) {
    out += fmt::format("  then optimized again: invalid {} -> {} ({})\n", r.retry->invalid_before(),
                       r.retry->invalid_after(), r.retry_kept ? "kept" : "not kept: no better");
  }
  if (r.interior) {
    out += fmt::format("  then, surface fixed: min scaled Jacobian {:.3f} -> {:.3f} ({:.2f} s)\n",
                       r.interior->min_scaled_jacobian_before,
                       r.interior->min_scaled_jacobian_after, r.interior->seconds);
  }
  if (r.surface_search.sweeps > 0) {
    out += fmt::format(
        "  then the worst nodes searched, surface nodes sliding: {:.3f} -> {:.3f} ({} moves)\n",
        r.surface_search.min_scaled_jacobian_before, r.surface_search.min_scaled_jacobian_after,
        r.surface_search.moves);
  }
  if (r.search.sweeps > 0) {
    out += fmt::format(
        "  then, surface fixed, the worst nodes searched: {:.3f} -> {:.3f} ({} moves)\n",
        r.search.min_scaled_jacobian_before, r.search.min_scaled_jacobian_after, r.search.moves);
  }
  return out;
}

namespace {
// "3 invalid, worst scaled Jacobian 0.012: meshed again with WHAT: ..."
std::string trial_line(const VariantTrial& f, std::string_view what) {
  if (!f.ran) return "";
  return fmt::format(
      "{} invalid, worst scaled Jacobian {:.3f}: meshed again with {}: {} invalid, worst {:.3f} "
      "({})\n",
      f.first.invalid, f.first.min_scaled_jacobian, what, f.after.invalid,
      f.after.min_scaled_jacobian, f.kept ? "kept" : "not kept: the first is the result");
}
}  // namespace

std::string fallback_line(const FallbackReport& f) {
  return trial_line(f, "the surface quads' worst angles opened first");
}

std::string interior_fallback_line(const InteriorFallbackReport& f) {
  return trial_line(f, fmt::format("the {} interior", interior_method_name(f.interior)));
}

}  // namespace femesh::cli

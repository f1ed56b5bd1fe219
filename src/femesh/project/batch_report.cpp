// See batch_report.hpp.
#include "femesh/project/batch_report.hpp"

#include <fmt/format.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/core/input_file.hpp"
#include "femesh/quality/hex_metric.hpp"
#include "femesh/quality/histogram_svg.hpp"
#include "femesh/quality/quality_histogram.hpp"
#include "femesh/quality/report_page.hpp"

namespace femesh {

namespace fs = std::filesystem;

namespace {

std::string csv_field(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c;
  }
  return q + "\"";
}

// The file's text, or "" where it is missing or unreadable (a subject not yet
// meshed).
std::string read_text(const fs::path& p) {
  try {
    return read_input_file(p);
  } catch (const InputError&) {
    return "";
  }
}

Histogram histogram_from_json(const nlohmann::json& j) {
  Histogram h;
  h.lo = j.value("lo", 0.0);
  h.hi = j.value("hi", 0.0);
  for (const auto& c : j.value("counts", nlohmann::json::array()))
    h.counts.push_back(c.get<Index>());
  h.num_below = j.value("num_below", Index{0});
  h.num_above = j.value("num_above", Index{0});
  h.num_undefined = j.value("num_undefined", Index{0});
  return h;
}

// What only this page has; report_page.hpp has the rest.
constexpr std::string_view kStyle = R"css(
th, td { padding: 0.3em 0.6em; vertical-align: middle; }
.counts span { display: inline-block; margin-right: 1em; padding: 0.3em 0.7em; border-radius: 4px; font-weight: 600; }
.ok { background: #e3f4e1; color: #1d5e1a; }
.invalid { background: #fdecd9; color: #8a4a11; }
.failed { background: #fbe3df; color: #8a1f11; }
td.id, td.msg { text-align: left; font-family: ui-monospace, Menlo, Consolas, monospace; }
td.msg { max-width: 24em; word-break: break-word; font-size: 0.85em; }
td.pic { width: 230px; text-align: center; }
td.hist { width: 260px; }
svg.thumbnail { max-width: 220px; height: auto; }
)css";

}  // namespace

std::vector<SubjectResult> collect_batch_results(const BatchManifest& manifest,
                                                 const fs::path& out) {
  std::vector<SubjectResult> r;
  for (const BatchSubject& s : manifest.subjects) r.push_back(read_subject_result(out, s.id));
  return r;
}

std::string batch_summary_csv(const std::vector<SubjectResult>& results) {
  std::string s = "id,status,hexes,invalid,min_scaled_jacobian,volume_ratio,seconds,message\n";
  for (const SubjectResult& r : results) {
    const bool meshed = r.status != SubjectStatus::failed;
    s += fmt::format(
        "{},{},{},{},{},{},{:.3f},{}\n", csv_field(r.id), subject_status_name(r.status),
        meshed ? std::to_string(r.hexes) : "", meshed ? std::to_string(r.invalid) : "",
        meshed ? fmt::format("{:.6g}", r.min_scaled_jacobian) : "",
        meshed ? fmt::format("{:.6g}", r.volume_ratio) : "", r.seconds, csv_field(r.message));
  }
  return s;
}

std::string batch_report_html(const BatchManifest& manifest,
                              const std::vector<SubjectResult>& results, const fs::path& out) {
  int ok = 0, invalid = 0, failed = 0;
  std::vector<double> min_sj, vol;
  double seconds = 0;
  for (const SubjectResult& r : results) {
    ok += r.status == SubjectStatus::ok;
    invalid += r.status == SubjectStatus::invalid;
    failed += r.status == SubjectStatus::failed;
    seconds += r.seconds;
    if (r.status != SubjectStatus::failed) {
      min_sj.push_back(r.min_scaled_jacobian);
      vol.push_back(r.volume_ratio);
    }
  }
  const HexMetricInfo& sj_info = metric_info(HexMetric::scaled_jacobian);
  std::string h = report_page_head("femesh batch: " + manifest.path.filename().string(), kStyle);
  h += "<h1>Cohort " + html_escape(manifest.path.string()) + "</h1>\n";
  h += fmt::format(
      "<p class=\"counts\"><span>{} subjects</span><span class=\"ok\">{} ok</span>"
      "<span class=\"invalid\">{} invalid</span><span class=\"failed\">{} failed</span>"
      "<span>{:.1f} s of meshing</span></p>\n",
      results.size(), ok, invalid, failed, seconds);
  h += "<h2>Distributions over the cohort</h2><div class=\"grid\">\n";
  if (!min_sj.empty()) {
    h += "<figure><figcaption>Minimum scaled Jacobian per subject</figcaption>" +
         histogram_svg(make_histogram(min_sj, {.max_bins = 12, .cut_below = false}),
                       "min_scaled_jacobian", sj_info.acceptable) +
         "</figure>\n";
    h += "<figure><figcaption>Volume ratio (mesh / surface) per subject</figcaption>" +
         histogram_svg(make_histogram(vol, {.max_bins = 12}), "volume_ratio",
                       MetricRange{0.98, 1.02}) +
         "</figure>\n";
  }
  h += "</div>\n<h2>Subjects</h2>\n<table><tr><th>picture</th><th>id</th><th>status</th>"
       "<th>hexes</th><th>invalid</th><th>min scaled Jacobian</th><th>volume ratio</th>"
       "<th>seconds</th><th>scaled Jacobian</th><th>message</th></tr>\n";
  for (const SubjectResult& r : results) {
    const std::string status = subject_status_name(r.status);
    std::string pic, hist;
    if (r.status != SubjectStatus::failed) {
      pic = read_text(subject_file(out, r.id, ".svg"));
      try {
        const nlohmann::json j = nlohmann::json::parse(read_text(subject_file(out, r.id, ".json")));
        const auto* hj = j.contains("histograms") ? &j["histograms"]["scaled_jacobian"] : nullptr;
        if (hj && hj->is_object()) hist = histogram_svg(histogram_from_json(*hj), sj_info);
      } catch (const nlohmann::json::exception&) {
      }
    }
    const bool meshed = r.status != SubjectStatus::failed;
    h += fmt::format(
        "<tr class=\"{0}\"><td class=\"pic\">{1}</td><td class=\"id\">{2}</td>"
        "<td class=\"{0}\">{0}</td><td>{3}</td><td>{4}</td><td>{5}</td><td>{6}</td>"
        "<td>{7:.2f}</td><td class=\"hist\">{8}</td><td class=\"msg\">{9}</td></tr>\n",
        status, pic, html_escape(r.id), meshed ? std::to_string(r.hexes) : "",
        meshed ? std::to_string(r.invalid) : "",
        meshed ? fmt::format("{:.3f}", r.min_scaled_jacobian) : "",
        meshed ? fmt::format("{:.4f}", r.volume_ratio) : "", r.seconds, hist,
        html_escape(r.message));
  }
  h += "</table>\n<p>Each picture is the mesh's boundary seen along its thinnest principal axis; "
       "grey faces belong to hexes of scaled Jacobian at least 0.3, orange below, red at or "
       "below 0.</p>\n</body></html>\n";
  return h;
}

void write_batch_summary(const BatchManifest& manifest, const std::vector<SubjectResult>& results,
                         const fs::path& out) {
  write_file_atomically(out / "summary.csv", batch_summary_csv(results));
  write_file_atomically(out / "report.html", batch_report_html(manifest, results, out));
}

}  // namespace femesh

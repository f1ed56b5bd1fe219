// The quality report as one self-contained HTML page; see quality_report_html.hpp.
#include "femesh/quality/quality_report_html.hpp"

#include <fmt/format.h>

#include "femesh/core/atomic_write.hpp"
#include "femesh/quality/histogram_svg.hpp"
#include "femesh/quality/quality_format.hpp"
#include "femesh/quality/report_page.hpp"

namespace femesh {
namespace {

// What only this page has; report_page.hpp has the rest (all inline, so that
// the page needs nothing but itself).
constexpr std::string_view kStyle = R"css(
body { max-width: 1200px; }
.file { font-family: ui-monospace, Menlo, Consolas, monospace; word-break: break-all; }
.verdict { font-size: 1.15em; font-weight: 600; padding: 0.6em 0.9em; border-radius: 4px; }
.verdict.valid { background: #e3f4e1; color: #1d5e1a; }
.verdict.invalid { background: #fbe3df; color: #8a1f11; }
td.name, th.name { text-align: left; font-family: ui-monospace, Menlo, Consolas, monospace; }
td.warn { background: #fdecd9; font-weight: 600; }
td.bad { background: #fbe3df; font-weight: 600; }
figcaption { font-family: ui-monospace, Menlo, Consolas, monospace; }
figure p { margin: 0.2em 0; font-size: 0.8em; color: #555; }
)css";

std::string td(const std::string& text, const char* cls = nullptr) {
  return cls == nullptr ? "<td>" + text + "</td>"
                        : fmt::format("<td class=\"{}\">{}</td>", cls, text);
}

std::string percent(Index count, Index total) {
  if (total == 0 || count == 0) return "";
  return fmt::format(" ({:.2g} %)",
                     100.0 * static_cast<double>(count) / static_cast<double>(total));
}

std::string header_html(const QualityReport& r) {
  const QualitySummary& s = r.summary;
  std::string out = "<header><h1>femesh mesh quality</h1>";
  out += "<p class=\"file\">" + html_escape(r.file) + "</p>";
  out += fmt::format(
      "<p class=\"counts\">{} nodes, {} hexahedra{}</p>", r.num_nodes, r.num_hexes,
      r.num_skipped_cells > 0 ? fmt::format(" ({} other cells skipped)", r.num_skipped_cells) : "");
  if (r.valid) {
    out +=
        "<p class=\"verdict valid\" id=\"verdict\">VALID: the Jacobian determinant of every "
        "element is proven positive everywhere, and no face is shared by more than two "
        "elements.</p>";
  } else {
    out += fmt::format(
        "<p class=\"verdict invalid\" id=\"verdict\">INVALID: {} of {} elements are not proven "
        "valid{}.</p>",
        s.num_invalid, s.num_hexes,
        r.topology.num_faces_shared_by_more_than_two > 0
            ? fmt::format(", {} faces are shared by more than two elements",
                          r.topology.num_faces_shared_by_more_than_two)
            : "");
  }
  out += "<ul class=\"validity\">";
  out += fmt::format("<li>{} elements with Verdict's Jacobian or a corner determinant &le; 0</li>",
                     s.num_invalid_at_corners);
  out += fmt::format(
      "<li>{} more with positive corners but a Bernstein coefficient of det J &le; 0 (may fold "
      "inside, where the solver's Gauss points are)</li>",
      s.num_invalid - s.num_invalid_at_corners);
  out += fmt::format("<li>{} elements with scaled Jacobian &lt; 0.2</li>",
                     s.num_scaled_jacobian_below_0_2);
  const HexTopologyReport& t = r.topology;
  out += fmt::format(
      "<li>{} faces, {} on the boundary ({}), {} shared by more than two elements, {} duplicate "
      "elements, {} unused nodes</li>",
      t.num_faces, t.num_boundary_faces, t.boundary_closed() ? "closed" : "open",
      t.num_faces_shared_by_more_than_two, t.num_duplicate_hexes, t.num_unused_nodes);
  out += "</ul></header>";
  return out;
}

std::string summary_row(const std::string& name, const std::string& meaning, const MetricSummary& m,
                        const HexMetricInfo* info, Index num_hexes, const char* row_class) {
  std::string row = fmt::format("<tr class=\"{}\" data-metric=\"{}\" title=\"{}\">", row_class,
                                name, html_escape(meaning));
  row += td(name, "name");
  row += td(format_quality_number(m.min)) + td(format_quality_number(m.mean)) +
         td(format_quality_number(m.max));
  const bool has_acceptable = info != nullptr && info->has_acceptable;
  row += td(has_acceptable ? format_range(info->acceptable) : "\u2014");
  row += td(info != nullptr ? format_range(info->full) : "\u2014");
  row += has_acceptable ? td(std::to_string(m.num_outside_acceptable) +
                                 percent(m.num_outside_acceptable, num_hexes),
                             m.num_outside_acceptable > 0 ? "warn" : nullptr)
                        : td("\u2014");
  row += td(std::to_string(m.num_undefined), m.num_undefined > 0 ? "warn" : nullptr);
  return row + "</tr>";
}

std::string summary_html(const QualityReport& r) {
  const QualitySummary& s = r.summary;
  std::string out =
      "<section id=\"summary\"><h2>Summary</h2><table class=\"summary\"><thead><tr>"
      "<th class=\"name\">metric</th><th>min</th><th>mean</th><th>max</th>"
      "<th>acceptable</th><th>full range</th><th>outside acceptable</th><th>undefined</th>"
      "</tr></thead><tbody>";
  for (const HexMetricInfo& info : kHexMetricInfo) {
    out += summary_row(std::string(info.name), std::string(info.meaning), s[info.metric], &info,
                       s.num_hexes, "metric");
  }
  out += summary_row("min_corner_det", "smallest of the 8 corner determinants", s.min_corner_det,
                     nullptr, s.num_hexes, "determinant");
  out += summary_row("min_jacobian_bound",
                     "smallest Bernstein coefficient of det J: > 0 proves det J > 0 everywhere",
                     s.min_jacobian_bound, nullptr, s.num_hexes, "determinant");
  out += "</tbody></table>";
  out += fmt::format(
      "<p class=\"note\">Ranges from the Verdict manual (Stimpson et al., SAND2007-1751); "
      "\u221e is Verdict's DBL_MAX = 1e30, also its value where a metric is undefined (a "
      "zero-length edge, a folded corner): such values are counted as undefined, left out of "
      "the mean and counted outside the acceptable range. The mean of the scaled Jacobian "
      "counts an undefined one as &minus;1. Size metrics are relative to the mean element "
      "volume {}. Hover a row for the metric's meaning.</p></section>",
      format_quality_number(s.reference_volume));
  return out;
}

std::string histograms_html(const QualityReport& r) {
  std::string out = "<section id=\"histograms\"><h2>Histograms</h2>";
  if (r.histograms.size() != kHexMetrics.size()) {
    return out + "<p class=\"note\">not computed</p></section>";
  }
  out += "<div class=\"grid\">";
  for (const HexMetricInfo& info : kHexMetricInfo) {
    const Histogram& h = r.histograms[index_of(info.metric)];
    out += fmt::format("<figure id=\"histogram-{}\"><figcaption>{}</figcaption>", info.name,
                       info.name);
    out += histogram_svg(h, info);
    std::string note = fmt::format("{} bins", h.counts.size());
    if (h.num_below + h.num_above > 0) {
      note += fmt::format(
          "; {} below and {} above the drawn range (outliers that would have "
          "squeezed the rest into a few bars), not drawn",
          h.num_below, h.num_above);
    }
    if (h.num_undefined > 0) {
      note += fmt::format("; {} undefined (1e30), not drawn", h.num_undefined);
    }
    if (info.has_acceptable) note += "; acceptable " + format_range(info.acceptable) + " shaded";
    out += "<p>" + note + "</p></figure>";
  }
  return out + "</div></section>";
}

std::string worst_html(const QualityReport& r) {
  std::string out = fmt::format(
      "<section id=\"worst\"><h2>The {} worst elements</h2><p class=\"note\">Elements not "
      "proven valid first, then by increasing scaled Jacobian (an undefined one counts as "
      "&minus;1). Element id: the element's position in the file, from 1 (the element number "
      "of the .inp femesh writes); block: {}; centroid: the mean of its 8 nodes.</p>",
      r.worst.size(),
      r.has_block_ids ? "the building block it belongs to"
                      : "unknown (the file has no block ids; femesh's .vtu has them)");
  out +=
      "<table class=\"worst\"><thead><tr><th>rank</th><th>element id</th><th>block</th>"
      "<th>x</th><th>y</th><th>z</th><th>scaled Jacobian</th><th>min corner det</th>"
      "<th>min Jacobian bound</th><th>valid</th></tr></thead><tbody>";
  for (size_t i = 0; i < r.worst.size(); ++i) {
    const WorstElement& w = r.worst[i];
    out += "<tr>" + td(std::to_string(i + 1)) + td(std::to_string(w.element_id)) +
           td(w.block ? std::to_string(*w.block) : "\u2014") +
           td(format_quality_number(w.centroid[0])) + td(format_quality_number(w.centroid[1])) +
           td(format_quality_number(w.centroid[2])) +
           td(w.scaled_jacobian >= 1e30 ? "undefined" : format_quality_number(w.scaled_jacobian),
              w.scaled_jacobian <= 0 || w.scaled_jacobian >= 1e30 ? "bad" : nullptr) +
           td(format_quality_number(w.min_corner_det), w.min_corner_det <= 0 ? "bad" : nullptr) +
           td(format_quality_number(w.min_jacobian_bound),
              w.min_jacobian_bound <= 0 ? "bad" : nullptr) +
           td(w.valid ? "yes" : "no", w.valid ? nullptr : "bad") + "</tr>";
  }
  return out + "</tbody></table></section>";
}

// The CT moduli: their histogram and the table of materials.
std::string materials_html(const ReportMaterials& m, Index num_hexes) {
  std::string out = "<section id=\"materials\"><h2>Materials</h2>";
  out += "<p class=\"note\">Element moduli from " + html_escape(m.source) + ".</p>";
  out +=
      "<div class=\"grid\"><figure id=\"histogram-modulus\"><figcaption>modulus "
      "(MPa)</figcaption>";
  out += histogram_svg(m.modulus, "modulus", std::nullopt);
  std::string note = fmt::format("{} bins", m.modulus.counts.size());
  if (m.modulus.num_below + m.modulus.num_above > 0) {
    note += fmt::format("; {} below and {} above the drawn range, not drawn", m.modulus.num_below,
                        m.modulus.num_above);
  }
  out += "<p>" + note + "</p></figure></div>";
  out +=
      "<table class=\"materials\"><thead><tr><th class=\"name\">material</th><th>E (MPa)</th>"
      "<th>&nu;</th><th>&rho; (g/cm&sup3;)</th><th>elements</th><th>E of its elements "
      "(MPa)</th></tr></thead><tbody>";
  for (const ReportMaterial& r : m.materials) {
    out +=
        "<tr>" + td(html_escape(r.name), "name") + td(format_quality_number(r.modulus)) +
        td(format_quality_number(r.poisson_ratio)) +
        td(r.density > 0 ? format_quality_number(r.density) : "\u2014") +
        td(std::to_string(r.num_elements) + percent(r.num_elements, num_hexes)) +
        td(format_quality_number(r.modulus_min) + " .. " + format_quality_number(r.modulus_max)) +
        "</tr>";
  }
  return out + "</tbody></table></section>";
}

}  // namespace

std::string quality_report_html(const QualityReport& r) {
  std::string page = report_page_head("femesh quality: " + r.file, kStyle);
  page += header_html(r);
  page += summary_html(r);
  page += histograms_html(r);
  if (r.materials) page += materials_html(*r.materials, r.num_hexes);
  page += worst_html(r);
  page +=
      "<footer><p class=\"note\">Written by femesh quality. Definitions: docs/quality.md and the "
      "Verdict manual; femesh follows them where VTK 9.1's Verdict code does not (edge ratio "
      "over all 12 edges; aspect Frobenius undefined at a folded corner).</p></footer>";
  page += "</body></html>\n";
  return page;
}

void write_quality_report_html(const std::filesystem::path& path, const QualityReport& report) {
  write_file_atomically(path, quality_report_html(report));
}

}  // namespace femesh

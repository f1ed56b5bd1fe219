// A quality report as one self-contained HTML page.
//
// quality_report_html(report) renders, with inline CSS and inline SVG only (no
// script, font, image or any other file or network resource, so the page opens
// anywhere and can be mailed):
//   * the file, node and hex counts and the validity verdict with its counts;
//   * a summary table: per metric min / mean / max, Verdict's acceptable and
//     full ranges, the count outside the acceptable range, undefined values
//     (table.summary, one tr.metric per metric, then the two determinants);
//   * one histogram per metric (svg.histogram with data-metric="<name>"): bars
//     inside the acceptable range (shaded) in blue, outside it in orange;
//     clipped tails and Verdict's undefined 1e30 values are counted in the
//     caption, not drawn;
//   * the worst elements (table.worst): element id from 1, block, centroid,
//     scaled Jacobian, corner determinant, Bernstein bound, validity.
// Text from the report (the file name) is HTML-escaped.
// write_quality_report_html(path, report) writes it atomically
// (core/atomic_write.hpp); throws InputError naming `path` on failure.
#pragma once

#include <filesystem>
#include <string>

#include "femesh/quality/quality_report.hpp"

namespace femesh {

std::string quality_report_html(const QualityReport& report);

void write_quality_report_html(const std::filesystem::path& path, const QualityReport& report);

}  // namespace femesh

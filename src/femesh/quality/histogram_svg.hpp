// One metric's histogram as an inline SVG element, for the HTML report.
//
// histogram_svg(h, info) draws the bins of h as bars (rect.bar; rect.bar.outside
// when the bin's centre lies outside info's acceptable range, which is shaded
// as rect.acceptable), a baseline, the largest count and the range ends as
// text; each bar's <title> gives its interval and count (a tooltip, no
// script). The root is <svg class="histogram" data-metric="<info.name>">, with
// no namespace URL, styled by the page's CSS. Bins and counts are drawn as
// they are: the caller describes clipped tails and undefined values.
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "femesh/quality/hex_metric.hpp"
#include "femesh/quality/quality_histogram.hpp"

namespace femesh {

std::string histogram_svg(const Histogram& h, const HexMetricInfo& info);

// The same for any quantity (the CT modulus): data-metric="<name>", the
// acceptable range shaded if given.
std::string histogram_svg(const Histogram& h, std::string_view name,
                          const std::optional<MetricRange>& acceptable);

// Escapes &, <, >, " and ' for HTML text and attributes.
std::string html_escape(const std::string& s);

}  // namespace femesh

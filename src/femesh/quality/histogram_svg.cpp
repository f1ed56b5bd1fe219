// Inline SVG histograms; see histogram_svg.hpp.
#include "femesh/quality/histogram_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "femesh/quality/quality_format.hpp"

namespace femesh {
namespace {

// The drawing, in SVG user units: plot area [kLeft, kRight] x [kTop, kBottom].
constexpr double kWidth = 360, kHeight = 170;
constexpr double kLeft = 44, kRight = 352, kTop = 12, kBottom = 134;

}  // namespace

std::string html_escape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&#39;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string histogram_svg(const Histogram& h, const HexMetricInfo& info) {
  return histogram_svg(
      h, info.name,
      info.has_acceptable ? std::optional<MetricRange>(info.acceptable) : std::nullopt);
}

std::string histogram_svg(const Histogram& h, std::string_view name,
                          const std::optional<MetricRange>& acceptable_range) {
  const bool has_acceptable = acceptable_range.has_value();
  const MetricRange acceptable = acceptable_range.value_or(MetricRange{});
  const std::string escaped = html_escape(std::string(name));
  std::string svg = fmt::format(
      "<svg class=\"histogram\" data-metric=\"{}\" viewBox=\"0 0 {} {}\" role=\"img\" "
      "aria-label=\"histogram of {}\">",
      escaped, kWidth, kHeight, escaped);
  const double plot_w = kRight - kLeft, plot_h = kBottom - kTop;
  if (h.counts.empty()) {
    svg += fmt::format(
        "<text class=\"empty\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">no "
        "defined values</text></svg>",
        kWidth / 2, kHeight / 2);
    return svg;
  }
  const bool single = h.hi == h.lo;
  // x of a value; a single-valued histogram is one bar across the plot.
  auto x_of = [&](double v) {
    return single ? kLeft + 0.5 * plot_w : kLeft + (v - h.lo) / (h.hi - h.lo) * plot_w;
  };
  if (has_acceptable) {
    if (single) {
      if (acceptable.contains(h.lo)) {
        svg += fmt::format(
            "<rect class=\"acceptable\" x=\"{:.2f}\" y=\"{}\" width=\"{:.2f}\" "
            "height=\"{}\"/>",
            kLeft, kTop, plot_w, plot_h);
      }
    } else {
      const double a = std::clamp(x_of(std::max(acceptable.lo, h.lo)), kLeft, kRight);
      const double b = std::clamp(x_of(std::min(acceptable.hi, h.hi)), kLeft, kRight);
      if (b > a) {
        svg += fmt::format(
            "<rect class=\"acceptable\" x=\"{:.2f}\" y=\"{}\" width=\"{:.2f}\" "
            "height=\"{}\"><title>acceptable {}</title></rect>",
            a, kTop, b - a, plot_h, format_range(acceptable));
      }
    }
  }
  const Index max_count = *std::max_element(h.counts.begin(), h.counts.end());
  const size_t k = h.counts.size();
  const double bar_w = plot_w / static_cast<double>(k), width = h.bin_width();
  for (size_t i = 0; i < k; ++i) {
    if (h.counts[i] == 0) continue;
    const double from = h.lo + static_cast<double>(i) * width, to = from + width;
    const double centre = single ? h.lo : 0.5 * (from + to);
    const bool outside = has_acceptable && !acceptable.contains(centre);
    const double bar_h = plot_h * static_cast<double>(h.counts[i]) / static_cast<double>(max_count);
    // A bar of one element stays visible at any scale.
    const double drawn_h = std::max(bar_h, 1.0);
    svg += fmt::format(
        "<rect class=\"bar{}\" x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\">"
        "<title>{}: {} hexes</title></rect>",
        outside ? " outside" : "", kLeft + static_cast<double>(i) * bar_w, kBottom - drawn_h,
        std::max(bar_w - 0.5, 0.5), drawn_h,
        single ? format_quality_number(h.lo)
               : "[" + format_quality_number(from) + ", " + format_quality_number(to) +
                     (i + 1 == k ? "]" : ")"),
        h.counts[i]);
  }
  svg += fmt::format("<line class=\"axis\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>", kLeft,
                     kBottom, kRight, kBottom);
  svg += fmt::format("<line class=\"axis\" x1=\"{}\" y1=\"{}\" x2=\"{}\" y2=\"{}\"/>", kLeft, kTop,
                     kLeft, kBottom);
  svg += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>",
                     kLeft - 4, kTop + 8, max_count);
  svg += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"end\">0</text>",
                     kLeft - 4, kBottom);
  const double label_y = kBottom + 16;
  if (single) {
    svg += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
                       x_of(h.lo), label_y, format_quality_number(h.lo));
  } else {
    svg += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"start\">{}</text>",
                       kLeft, label_y, format_quality_number(h.lo));
    svg += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"middle\">{}</text>",
                       kLeft + plot_w / 2, label_y, format_quality_number(0.5 * (h.lo + h.hi)));
    svg += fmt::format("<text class=\"tick\" x=\"{}\" y=\"{}\" text-anchor=\"end\">{}</text>",
                       kRight, label_y, format_quality_number(h.hi));
  }
  if (h.num_below > 0) {
    svg += fmt::format(
        "<text class=\"tail\" x=\"{}\" y=\"{}\" text-anchor=\"start\">\u25c0 {} "
        "below</text>",
        kLeft + 2, kTop + 8, h.num_below);
  }
  if (h.num_above > 0) {
    svg += fmt::format(
        "<text class=\"tail\" x=\"{}\" y=\"{}\" text-anchor=\"end\">{} above "
        "\u25b6</text>",
        kRight - 2, kTop + 8, h.num_above);
  }
  svg += "</svg>";
  return svg;
}

}  // namespace femesh

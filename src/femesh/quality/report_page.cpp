// See report_page.hpp.
#include "femesh/quality/report_page.hpp"

#include "femesh/quality/histogram_svg.hpp"

namespace femesh {
namespace {

constexpr std::string_view kSharedStyle = R"css(
body { font-family: system-ui, -apple-system, "Segoe UI", Helvetica, Arial, sans-serif;
       margin: 2em auto; max-width: 1300px; padding: 0 1em; color: #222; }
h1 { font-size: 1.6em; margin-bottom: 0.2em; }
h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #ccc; }
table { border-collapse: collapse; font-size: 0.9em; }
th, td { padding: 0.25em 0.6em; border-bottom: 1px solid #e4e4e4; text-align: right; }
th { background: #f4f4f4; }
.grid { display: grid; grid-template-columns: repeat(auto-fill, minmax(360px, 1fr)); gap: 1em; }
figure { margin: 0; border: 1px solid #e4e4e4; border-radius: 4px; padding: 0.5em; }
figcaption { font-weight: 600; }
svg.histogram { width: 100%; height: auto; }
svg.histogram rect.acceptable { fill: #e3f4e1; }
svg.histogram rect.bar { fill: #3f77b5; }
svg.histogram rect.bar.outside { fill: #e07b39; }
svg.histogram line.axis { stroke: #555; stroke-width: 1; }
svg.histogram text { font-size: 10px; fill: #444; }
svg.histogram text.tail { fill: #a33; }
.note { font-size: 0.85em; color: #555; }
)css";

}  // namespace

std::string report_page_head(const std::string& title, std::string_view page_css) {
  std::string h = "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">";
  h += "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">";
  h += "<title>" + html_escape(title) + "</title><style>";
  h += kSharedStyle;
  h += page_css;
  h += "</style></head><body>\n";
  return h;
}

}  // namespace femesh

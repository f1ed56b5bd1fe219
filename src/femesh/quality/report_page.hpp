// The frame of femesh's self-contained HTML reports (`femesh quality
// --report`, `femesh batch`'s report.html): the head with inline CSS and the
// style every report shares (page, headings, tables, figure grid, and the
// classes histogram_svg.hpp draws with), so the pages look alike and need no
// other file or network resource.
#pragma once

#include <string>
#include <string_view>

namespace femesh {

// "<!DOCTYPE html>...<head>...</head><body>": `title` is HTML-escaped;
// `page_css` follows the shared rules, so a page can add or override.
std::string report_page_head(const std::string& title, std::string_view page_css);

}  // namespace femesh

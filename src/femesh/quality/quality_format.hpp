// Quality numbers for people, shared by the CLI table and the HTML report.
//
// format_quality_number(x): 4 significant digits ("0.8123", "1.5e+04"), 0 as
// "0", Verdict's +-1e30 (its DBL_MAX: undefined, or an unbounded range) as
// "∞" / "−∞", NaN as "NaN". format_range(r): "[lo, hi]" with the same.
#pragma once

#include <string>

#include "femesh/quality/hex_metric.hpp"

namespace femesh {

std::string format_quality_number(double x);

std::string format_range(const MetricRange& r);

}  // namespace femesh

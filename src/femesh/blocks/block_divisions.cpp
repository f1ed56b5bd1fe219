#include "femesh/blocks/block_divisions.hpp"

#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <vector>

#include "femesh/core/error.hpp"

namespace femesh {

Divisions parse_divisions(const std::string& text) {
  std::vector<long long> values;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t comma = std::min(text.find(',', start), text.size());
    long long v = 0;
    const char* first = text.data() + start;
    const char* last = text.data() + comma;
    auto [ptr, ec] = std::from_chars(first, last, v);
    if (ec != std::errc() || ptr != last || first == last) {
      throw InputError("--divisions", fmt::format("'{}' is not N or I,J,K with integers", text));
    }
    values.push_back(v);
    start = comma + 1;
  }
  if (values.size() != 1 && values.size() != 3) {
    throw InputError("--divisions", fmt::format("'{}' must be N or I,J,K", text));
  }
  if (values.size() == 1) values = {values[0], values[0], values[0]};
  Divisions d;
  for (int a = 0; a < 3; ++a) {
    if (values[a] <= 0) {
      throw InputError("--divisions", fmt::format("'{}': every division must be >= 1", text));
    }
    if (values[a] > 1'000'000) {
      throw InputError("--divisions",
                       fmt::format("'{}': {} divisions along one axis is absurd", text, values[a]));
    }
    d[a] = static_cast<Index>(values[a]);
  }
  return d;
}

Divisions block_divisions(const BlockCorners& corners, const SeedOptions& options) {
  Divisions d{};
  if (options.divisions && options.element_size) {
    throw InputError("seeds", "give one of --divisions and --element-size, not both");
  }
  if (options.divisions) {
    d = *options.divisions;
    for (Index n : d) {
      if (n <= 0) throw InputError("--divisions", "every division must be >= 1");
    }
  } else {
    double h = 0;
    if (options.element_size) {
      h = *options.element_size;
    } else {
      const double volume = mean_edge_length(corners, 0) * mean_edge_length(corners, 1) *
                            mean_edge_length(corners, 2);
      h = std::cbrt(volume /
                    static_cast<double>(std::max<std::int64_t>(1, options.default_num_hexes)));
    }
    if (!(h > 0) || !std::isfinite(h)) {
      throw InputError("--element-size", "must be a positive finite length");
    }
    for (int a = 0; a < 3; ++a) {
      const double n = std::ceil(mean_edge_length(corners, a) / h - 1e-9);
      if (n > 1e6) {
        throw InputError("--element-size",
                         fmt::format("{} gives {:.3g} divisions along axis {}: absurd", h, n, a));
      }
      d[a] = std::max<Index>(1, static_cast<Index>(n));
    }
  }
  const std::int64_t total = std::int64_t{d[0]} * d[1] * d[2];
  if (total > options.max_hexes) {
    throw InputError("seeds",
                     fmt::format("{}x{}x{} = {} hexes is over the limit of {} "
                                 "(about {:.1f} GB of memory); use --max-elements to raise it",
                                 d[0], d[1], d[2], total, options.max_hexes,
                                 static_cast<double>(total) * 250e-9));
  }
  return d;
}

}  // namespace femesh

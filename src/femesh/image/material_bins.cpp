// Modulus bins; see material_bins.hpp.
#include "femesh/image/material_bins.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "femesh/core/error.hpp"

namespace femesh {

std::string_view binning_method_name(BinningMethod m) {
  switch (m) {
    case BinningMethod::equal_width:
      return "equal_width";
    case BinningMethod::equal_count:
      return "equal_count";
    case BinningMethod::boundaries:
      return "boundaries";
    case BinningMethod::gap:
      return "gap";
    case BinningMethod::homogeneous:
      return "homogeneous";
  }
  return "?";
}

BinningMethod parse_binning_method(std::string_view text, const std::string& where) {
  for (BinningMethod m :
       {BinningMethod::equal_width, BinningMethod::equal_count, BinningMethod::boundaries,
        BinningMethod::gap, BinningMethod::homogeneous}) {
    if (text == binning_method_name(m)) return m;
  }
  throw InputError(where, "unknown binning '" + std::string(text) +
                              "' (valid: equal_width, equal_count, boundaries, gap, homogeneous)");
}

namespace {

void check_poisson(double nu, const std::string& where) {
  if (!(nu > -1.0 && nu < 0.5)) throw InputError(where, "Poisson's ratio must lie in (-1, 0.5)");
}

// Raw bin of each element (any non-negative ids, possibly with gaps).
std::vector<std::int32_t> raw_bins(std::span<const double> e, const BinningOptions& o) {
  const size_t n = e.size();
  std::vector<std::int32_t> bin(n, 0);
  switch (o.method) {
    case BinningMethod::homogeneous:
      break;
    case BinningMethod::equal_width: {
      if (o.num_bins < 1) throw InputError("num_bins", "must be >= 1");
      const auto [lo_it, hi_it] = std::minmax_element(e.begin(), e.end());
      const double lo = *lo_it, hi = *hi_it;
      const double w = (hi - lo) / o.num_bins;
      for (size_t h = 0; h < n; ++h) {
        const int b = w > 0 ? static_cast<int>((e[h] - lo) / w) : 0;
        bin[h] = std::clamp(b, 0, o.num_bins - 1);
      }
      break;
    }
    case BinningMethod::equal_count: {
      if (o.num_bins < 1) throw InputError("num_bins", "must be >= 1");
      std::vector<double> sorted(e.begin(), e.end());
      std::sort(sorted.begin(), sorted.end());
      std::vector<double> lower;  // lower limit of bins 1..N-1
      for (int b = 1; b < o.num_bins; ++b) {
        lower.push_back(sorted[static_cast<size_t>(b) * n / static_cast<size_t>(o.num_bins)]);
      }
      for (size_t h = 0; h < n; ++h) {
        bin[h] = static_cast<std::int32_t>(std::upper_bound(lower.begin(), lower.end(), e[h]) -
                                           lower.begin());
      }
      break;
    }
    case BinningMethod::boundaries: {
      if (o.boundaries.empty()) throw InputError("boundaries", "give at least one limit (MPa)");
      for (size_t i = 0; i < o.boundaries.size(); ++i) {
        if (!std::isfinite(o.boundaries[i]) ||
            (i > 0 && !(o.boundaries[i] > o.boundaries[i - 1]))) {
          throw InputError("boundaries", "must be finite and strictly increasing (MPa)");
        }
      }
      for (size_t h = 0; h < n; ++h) {
        bin[h] = static_cast<std::int32_t>(
            std::upper_bound(o.boundaries.begin(), o.boundaries.end(), e[h]) -
            o.boundaries.begin());
      }
      break;
    }
    case BinningMethod::gap: {
      if (!(o.gap > 0)) throw InputError("gap", "must be > 0 (MPa)");
      std::vector<std::int32_t> order(n);
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
        return e[a] < e[b] || (e[a] == e[b] && a < b);
      });
      std::int32_t current = 0;
      double start = n > 0 ? e[order[0]] : 0.0;
      for (std::int32_t h : order) {
        if (e[h] - start > o.gap) {
          ++current;
          start = e[h];
        }
        bin[h] = current;
      }
      break;
    }
  }
  return bin;
}

}  // namespace

MaterialBins bin_materials(std::span<const double> modulus, std::span<const double> density,
                           const BinningOptions& options) {
  const size_t n = modulus.size();
  if (n == 0) throw InputError("materials", "no elements to group");
  if (!density.empty() && density.size() != n) {
    throw InputError("materials", "density and modulus have different lengths");
  }
  check_poisson(options.poisson_ratio, "poisson_ratio");
  if (options.homogeneous_modulus && !(*options.homogeneous_modulus > 0)) {
    throw InputError("homogeneous_modulus", "must be > 0 (MPa)");
  }
  const std::vector<std::int32_t> raw = raw_bins(modulus, options);
  const std::int32_t num_raw = *std::max_element(raw.begin(), raw.end()) + 1;

  struct Acc {
    double sum = 0, max = -INFINITY, min = INFINITY, rho = 0;
    Index count = 0;
  };
  std::vector<Acc> acc(static_cast<size_t>(num_raw));
  for (size_t h = 0; h < n; ++h) {
    Acc& a = acc[raw[h]];
    a.sum += modulus[h];
    a.max = std::max(a.max, modulus[h]);
    a.min = std::min(a.min, modulus[h]);
    a.rho += density.empty() ? 0.0 : density[h];
    ++a.count;
  }
  // Raw bins are ordered by E already (every method assigns increasing ids to
  // increasing moduli); drop the empty ones.
  std::vector<std::int32_t> renumber(static_cast<size_t>(num_raw), -1);
  MaterialBins out;
  for (std::int32_t b = 0; b < num_raw; ++b) {
    const Acc& a = acc[b];
    if (a.count == 0) continue;
    renumber[b] = static_cast<std::int32_t>(out.bins.size());
    MaterialBin m;
    m.lo = a.min;
    m.hi = a.max;
    m.modulus = options.bin_modulus == BinModulus::mean ? a.sum / a.count : a.max;
    if (options.method == BinningMethod::homogeneous && options.homogeneous_modulus) {
      m.modulus = *options.homogeneous_modulus;
    }
    m.density = a.rho / a.count;
    m.num_elements = a.count;
    out.bins.push_back(m);
  }
  if (!options.poisson_ratios.empty() && options.poisson_ratios.size() != out.bins.size()) {
    throw InputError("poisson_ratios", "gives " + std::to_string(options.poisson_ratios.size()) +
                                           " ratios for " + std::to_string(out.bins.size()) +
                                           " materials");
  }
  for (size_t b = 0; b < out.bins.size(); ++b) {
    const double nu =
        options.poisson_ratios.empty() ? options.poisson_ratio : options.poisson_ratios[b];
    check_poisson(nu, options.poisson_ratios.empty() ? "poisson_ratio"
                                                     : "poisson_ratios[" + std::to_string(b) + "]");
    out.bins[b].poisson_ratio = nu;
  }
  out.element_bin.resize(n);
  for (size_t h = 0; h < n; ++h) out.element_bin[h] = renumber[raw[h]];
  return out;
}

}  // namespace femesh

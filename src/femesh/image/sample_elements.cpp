// Per-element CT sampling: voxels inside, or Gauss integration; see sample_elements.hpp.
#include "femesh/image/sample_elements.hpp"

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/combinable.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "femesh/core/error.hpp"
#include "femesh/image/hex_trilinear_map.hpp"
#include "femesh/image/voxels_inside_hex.hpp"

namespace femesh {
namespace {

// Gauss-Legendre points and weights on [-1, 1], n = 1..5.
struct GaussRule {
  std::vector<Vec3> xi;
  std::vector<double> weight;
};

GaussRule gauss_rule(int n) {
  static const std::vector<std::vector<std::pair<double, double>>> rules = {
      {{0.0, 2.0}},
      {{-0.5773502691896257, 1.0}, {0.5773502691896257, 1.0}},
      {{-0.7745966692414834, 5.0 / 9}, {0.0, 8.0 / 9}, {0.7745966692414834, 5.0 / 9}},
      {{-0.8611363115940526, 0.3478548451374538},
       {-0.3399810435848563, 0.6521451548625461},
       {0.3399810435848563, 0.6521451548625461},
       {0.8611363115940526, 0.3478548451374538}},
      {{-0.9061798459386640, 0.2369268850561891},
       {-0.5384693101056831, 0.4786286704993665},
       {0.0, 0.5688888888888889},
       {0.5384693101056831, 0.4786286704993665},
       {0.9061798459386640, 0.2369268850561891}},
  };
  const auto& r = rules[static_cast<size_t>(n - 1)];
  GaussRule g;
  for (const auto& [z, wz] : r)
    for (const auto& [y, wy] : r)
      for (const auto& [x, wx] : r) {
        g.xi.emplace_back(x, y, z);
        g.weight.push_back(wx * wy * wz);
      }
  return g;
}

// Trilinear interpolation at continuous index u; the edge value is held
// outside the voxel centres.
struct Interpolator {
  const CtImage& im;
  double operator()(const Vec3& u) const {
    std::array<Index, 3> i0{};
    std::array<double, 3> t{};
    std::array<std::int64_t, 3> step{1, im.dims[0], std::int64_t{im.dims[0]} * im.dims[1]};
    for (int a = 0; a < 3; ++a) {
      const Index n = im.dims[a];
      if (n == 1) {
        i0[a] = 0;
        t[a] = 0;
        step[a] = 0;
        continue;
      }
      const double x = std::clamp(u[a], 0.0, static_cast<double>(n - 1));
      i0[a] = std::min(static_cast<Index>(x), n - 2);
      t[a] = x - i0[a];
    }
    const float* p = im.values.data() + im.linear_index(i0[0], i0[1], i0[2]);
    const double c00 = p[0] + t[0] * (p[step[0]] - p[0]);
    const double c10 = p[step[1]] + t[0] * (p[step[1] + step[0]] - p[step[1]]);
    const double c01 = p[step[2]] + t[0] * (p[step[2] + step[0]] - p[step[2]]);
    const double c11 =
        p[step[2] + step[1]] + t[0] * (p[step[2] + step[1] + step[0]] - p[step[2] + step[1]]);
    const double c0 = c00 + t[1] * (c10 - c00);
    const double c1 = c01 + t[1] * (c11 - c01);
    return c0 + t[2] * (c1 - c0);
  }
};

std::string bounds_text(const Bounds& b) {
  return fmt::format("[{:.6g}, {:.6g}, {:.6g}] .. [{:.6g}, {:.6g}, {:.6g}]", b.min[0], b.min[1],
                     b.min[2], b.max[0], b.max[1], b.max[2]);
}

constexpr Index kMetalBlock = 8;

// 1 for each 8^3 block of voxels holding a value above the threshold.
struct MetalMask {
  std::array<Index, 3> nb{};
  std::vector<std::uint8_t> flag;
  bool any = false;
  bool at(Index bi, Index bj, Index bk) const { return flag[bi + nb[0] * (bj + nb[1] * bk)] != 0; }
};

MetalMask metal_mask(const CtImage& im, double threshold) {
  MetalMask m;
  for (int a = 0; a < 3; ++a) m.nb[a] = (im.dims[a] + kMetalBlock - 1) / kMetalBlock;
  m.flag.assign(static_cast<size_t>(m.nb[0]) * m.nb[1] * m.nb[2], 0);
  // One task per slab of 8 slices: each flag is written by one task only.
  tbb::parallel_for(Index{0}, m.nb[2], [&](Index bk) {
    const Index k_end = std::min(im.dims[2], (bk + 1) * kMetalBlock);
    for (Index k = bk * kMetalBlock; k < k_end; ++k) {
      for (Index j = 0; j < im.dims[1]; ++j) {
        const float* row = im.values.data() + im.linear_index(0, j, k);
        for (Index i = 0; i < im.dims[0]; ++i) {
          if (row[i] > threshold) {
            m.flag[(i / kMetalBlock) + m.nb[0] * ((j / kMetalBlock) + m.nb[1] * bk)] = 1;
          }
        }
      }
    }
  });
  m.any = std::any_of(m.flag.begin(), m.flag.end(), [](std::uint8_t f) { return f != 0; });
  return m;
}

}  // namespace

std::string_view sampling_method_name(SamplingMethod m) {
  switch (m) {
    case SamplingMethod::voxel_mean:
      return "voxel_mean";
    case SamplingMethod::voxel_median:
      return "voxel_median";
    case SamplingMethod::voxel_max:
      return "voxel_max";
    case SamplingMethod::gauss_hu:
      return "gauss_hu";
    case SamplingMethod::gauss_modulus:
      return "gauss_modulus";
  }
  return "?";
}

SamplingMethod parse_sampling_method(std::string_view text, const std::string& where) {
  for (SamplingMethod m :
       {SamplingMethod::voxel_mean, SamplingMethod::voxel_median, SamplingMethod::voxel_max,
        SamplingMethod::gauss_hu, SamplingMethod::gauss_modulus}) {
    if (text == sampling_method_name(m)) return m;
  }
  throw InputError(where, "unknown sampling method '" + std::string(text) +
                              "' (valid: voxel_mean, voxel_median, voxel_max, gauss_hu, "
                              "gauss_modulus)");
}

void check_mesh_inside_image(const std::vector<Vec3>& nodes, const CtImage& image, Frame mesh_frame,
                             double tolerance_voxels) {
  const Mat3 to_lps = frame_change(mesh_frame, Frame::lps);
  Bounds mesh_bounds;
  Index num_outside = 0;
  for (const Vec3& p : nodes) {
    const Vec3 q = to_lps * p;
    mesh_bounds.add(q);
    const Vec3 u = image.physical_to_index(q);
    for (int a = 0; a < 3; ++a) {
      if (!(u[a] >= -0.5 - tolerance_voxels && u[a] <= image.dims[a] - 0.5 + tolerance_voxels)) {
        ++num_outside;
        break;
      }
    }
  }
  if (num_outside == 0) return;
  const Bounds ib = image.physical_bounds();
  const bool disjoint = (mesh_bounds.max.array() < ib.min.array()).any() ||
                        (mesh_bounds.min.array() > ib.max.array()).any() ||
                        num_outside == static_cast<Index>(nodes.size());
  throw InputError(
      "mesh",
      fmt::format("{} the image ({} of {} nodes outside); mesh bounds {}, image bounds {} (LPS, "
                  "mm{}). Check --image-frame / --surface-frame and that the mesh was made from "
                  "this scan",
                  disjoint ? "does not overlap" : "lies only partly inside", num_outside,
                  nodes.size(), bounds_text(mesh_bounds), bounds_text(ib),
                  mesh_frame == Frame::ras ? "; the mesh converted from RAS" : ""));
}

ElementCtValues sample_elements(const HexMesh& mesh, const CtImage& image, const DensityModulus& dm,
                                const SamplingOptions& options) {
  if (mesh.hexes.empty()) throw InputError("mesh", "has no elements to sample");
  if (image.num_voxels() == 0 ||
      static_cast<std::int64_t>(image.values.size()) != image.num_voxels()) {
    throw InputError("image", "has no voxels");
  }
  if (options.gauss_points < 1 || options.gauss_points > 5) {
    throw InputError("gauss_points", "must be 1..5 (points per direction)");
  }
  check_mesh_inside_image(mesh.nodes, image, options.mesh_frame, options.bounds_tolerance);

  // Nodes in the image's continuous index space.
  const Mat3 to_lps = frame_change(options.mesh_frame, Frame::lps);
  std::vector<Vec3> u(mesh.nodes.size());
  tbb::parallel_for(size_t{0}, u.size(),
                    [&](size_t n) { u[n] = image.physical_to_index(to_lps * mesh.nodes[n]); });

  const GaussRule gauss = gauss_rule(options.gauss_points);
  const Interpolator interpolate{image};
  const SamplingMethod method = options.method;
  const bool voxel_method = method == SamplingMethod::voxel_mean ||
                            method == SamplingMethod::voxel_median ||
                            method == SamplingMethod::voxel_max;
  const MetalMask metal = metal_mask(image, options.metal_threshold);

  const size_t num_hexes = mesh.hexes.size();
  ElementCtValues out;
  out.hu.resize(num_hexes);
  out.density.resize(num_hexes);
  out.modulus.resize(num_hexes);
  out.num_voxels.assign(num_hexes, 0);
  tbb::enumerable_thread_specific<std::vector<float>> median_buffers;
  tbb::combinable<Index> fallbacks([] { return Index{0}; });
  tbb::combinable<MetalReport> metal_reports;

  tbb::parallel_for(tbb::blocked_range<size_t>(0, num_hexes, 256), [&](const auto& range) {
    std::vector<float>& buffer = median_buffers.local();
    for (size_t h = range.begin(); h != range.end(); ++h) {
      std::array<Vec3, 8> x;
      for (int a = 0; a < 8; ++a) x[a] = u[mesh.hexes[h][a]];
      const HexTrilinearMap map(x);
      const IndexBox box = voxel_range(x, image.dims);

      if (metal.any) {
        bool touches = false;
        for (Index bk = box.lo[2] / kMetalBlock; bk <= box.hi[2] / kMetalBlock && !touches; ++bk)
          for (Index bj = box.lo[1] / kMetalBlock; bj <= box.hi[1] / kMetalBlock && !touches; ++bj)
            for (Index bi = box.lo[0] / kMetalBlock; bi <= box.hi[0] / kMetalBlock; ++bi)
              if (box.lo[0] <= box.hi[0] && metal.at(bi, bj, bk)) {
                touches = true;
                break;
              }
        if (touches) {
          MetalReport& m = metal_reports.local();
          std::int64_t found = 0;
          for (Index k = box.lo[2]; k <= box.hi[2]; ++k)
            for (Index j = box.lo[1]; j <= box.hi[1]; ++j)
              for (Index i = box.lo[0]; i <= box.hi[0]; ++i) {
                const float v = image.at(i, j, k);
                if (v > options.metal_threshold && map.contains(Vec3(i, j, k))) {
                  ++found;
                  m.max_hu = std::max(m.max_hu, static_cast<double>(v));
                  m.bounds.add(image.index_to_physical(Vec3(i, j, k)));
                }
              }
          if (found > 0) {
            m.num_voxels += found;
            ++m.num_elements;
          }
        }
      }

      if (voxel_method) {
        double sum = 0, mx = -std::numeric_limits<double>::infinity();
        std::int32_t count = 0;
        buffer.clear();
        for_each_voxel_run_inside_hex(x, map, box, [&](Index i0, Index i1, Index j, Index k) {
          const float* row = image.values.data() + image.linear_index(0, j, k);
          for (Index i = i0; i <= i1; ++i) {
            sum += row[i];
            mx = std::max(mx, static_cast<double>(row[i]));
          }
          count += i1 - i0 + 1;
          if (method == SamplingMethod::voxel_median)
            buffer.insert(buffer.end(), row + i0, row + i1 + 1);
        });
        out.num_voxels[h] = count;
        if (count > 0) {
          double hu = 0;
          if (method == SamplingMethod::voxel_mean) {
            hu = sum / count;
          } else if (method == SamplingMethod::voxel_max) {
            hu = mx;
          } else {
            const size_t mid = buffer.size() / 2;
            std::nth_element(buffer.begin(), buffer.begin() + mid, buffer.end());
            hu = buffer[mid];
            if (buffer.size() % 2 == 0) {
              const float below = *std::max_element(buffer.begin(), buffer.begin() + mid);
              hu = 0.5 * (hu + below);
            }
          }
          out.hu[h] = hu;
          out.density[h] = dm.density(hu);
          out.modulus[h] = dm.modulus(hu);
          continue;
        }
        ++fallbacks.local();
      }

      // Gauss integration (also the fallback of the voxel methods).
      double volume = 0, hu_sum = 0, rho_sum = 0, e_sum = 0;
      const bool integrate_modulus = method == SamplingMethod::gauss_modulus;
      for (size_t g = 0; g < gauss.xi.size(); ++g) {
        const double w = gauss.weight[g] * std::abs(map.jacobian(gauss.xi[g]).determinant());
        const double hu = interpolate(map.map(gauss.xi[g]));
        volume += w;
        hu_sum += w * hu;
        if (integrate_modulus) {
          const double rho = dm.density(hu);
          rho_sum += w * rho;
          e_sum += w * dm.modulus_of_density(rho);
        }
      }
      if (!(volume > 0)) {
        // A degenerate element: its centroid's value.
        const double hu = interpolate(map.map(Vec3::Zero()));
        volume = 1;
        hu_sum = hu;
        rho_sum = dm.density(hu);
        e_sum = dm.modulus(hu);
      }
      const double hu = hu_sum / volume;
      out.hu[h] = hu;
      if (integrate_modulus) {
        out.density[h] = rho_sum / volume;
        out.modulus[h] = e_sum / volume;
      } else {
        out.density[h] = dm.density(hu);
        out.modulus[h] = dm.modulus(hu);
      }
    }
  });
  out.num_fallback = fallbacks.combine(std::plus<>());
  metal_reports.combine_each([&](const MetalReport& m) {
    out.metal.num_voxels += m.num_voxels;
    out.metal.num_elements += m.num_elements;
    out.metal.max_hu = std::max(out.metal.max_hu, m.max_hu);
    if (!m.bounds.empty()) {
      out.metal.bounds.add(m.bounds.min);
      out.metal.bounds.add(m.bounds.max);
    }
  });
  return out;
}

}  // namespace femesh

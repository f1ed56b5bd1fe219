// Reading label maps and their per-label statistics; see label_map.hpp.
#include "femesh/image/label_map.hpp"

#include <fmt/format.h>

#include <cmath>
#include <map>

#include "femesh/core/error.hpp"

namespace femesh {

void check_label_values(const CtImage& image, const std::string& where) {
  constexpr float kLimit = 16777216.0f;  // 2^24: float's exact integers
  for (Index k = 0; k < image.dims[2]; ++k) {
    for (Index j = 0; j < image.dims[1]; ++j) {
      for (Index i = 0; i < image.dims[0]; ++i) {
        const float v = image.at(i, j, k);
        if (v != std::nearbyint(v) || std::abs(v) >= kLimit) {
          throw InputError(where, fmt::format("not a label map: voxel ({}, {}, {}) holds {:.9g}, "
                                              "not an integer label (below 2^24)",
                                              i, j, k, v));
        }
      }
    }
  }
}

ImageReadResult read_label_map(const std::filesystem::path& path, const ImageReadOptions& options) {
  ImageReadResult r = read_image_with_report(path, options);
  check_label_values(r.image, path.string());
  return r;
}

namespace {

struct Accumulator {
  std::int64_t count = 0;
  Vec3 min_centre = Vec3::Constant(std::numeric_limits<double>::infinity());
  Vec3 max_centre = Vec3::Constant(-std::numeric_limits<double>::infinity());
};

}  // namespace

LabelMapSummary label_statistics(const CtImage& image) {
  LabelMapSummary s;
  s.voxel_volume = image.spacing.prod();
  const Mat3 m = image.index_to_physical_matrix();
  // Half the extent of one voxel's box along each physical axis.
  const Vec3 half_box = 0.5 * m.cwiseAbs().rowwise().sum();
  std::map<std::int32_t, Accumulator> acc;
  // Labels come in runs along i: look the accumulator up once per run.
  for (Index k = 0; k < image.dims[2]; ++k) {
    for (Index j = 0; j < image.dims[1]; ++j) {
      const Vec3 row = image.origin + m.col(1) * j + m.col(2) * k;
      const std::int64_t base = image.linear_index(0, j, k);
      Index i = 0;
      while (i < image.dims[0]) {
        const auto label = static_cast<std::int32_t>(image.values[base + i]);
        Index end = i + 1;
        while (end < image.dims[0] && static_cast<std::int32_t>(image.values[base + end]) == label)
          ++end;
        if (label == 0) {
          s.background_voxels += end - i;
        } else {
          Accumulator& a = acc[label];
          a.count += end - i;
          // The run's centres lie on a segment: its two ends bound them.
          for (const Index e : {i, end - 1}) {
            const Vec3 p = row + m.col(0) * e;
            a.min_centre = a.min_centre.cwiseMin(p);
            a.max_centre = a.max_centre.cwiseMax(p);
          }
        }
        i = end;
      }
    }
  }
  for (const auto& [label, a] : acc) {
    LabelStatistics l;
    l.label = label;
    l.num_voxels = a.count;
    l.volume = static_cast<double>(a.count) * s.voxel_volume;
    l.bounds.min = a.min_centre - half_box;
    l.bounds.max = a.max_centre + half_box;
    s.labels.push_back(l);
  }
  return s;
}

std::string label_list(const LabelMapSummary& summary) {
  if (summary.labels.empty()) return "none";
  std::string out;
  for (const LabelStatistics& l : summary.labels) {
    if (!out.empty()) out += ", ";
    out += std::to_string(l.label);
  }
  return out;
}

const LabelStatistics& find_label(const LabelMapSummary& summary, std::int32_t label,
                                  const std::string& where) {
  if (label == 0) {
    throw InputError(where, "label 0 is the background; labels present: " + label_list(summary));
  }
  for (const LabelStatistics& l : summary.labels) {
    if (l.label == label) return l;
  }
  throw InputError(where, fmt::format("no label {} in the label map; labels present: {}", label,
                                      label_list(summary)));
}

}  // namespace femesh

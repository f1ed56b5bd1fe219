// A template project re-fitted to a new subject's surface: `femesh project
// refit` and the `template` column of `femesh batch` (docs/batch.md).
//
// The template's surface (its first part's) is registered onto the new one
// (surface/register_surfaces.hpp: principal axes, similarity ICP, affine ICP,
// and with `deform` a thin-plate spline). Then:
//   * every block vertex of the first part is mapped through that map; the
//     block structure, chain divisions and gradings, locks, meshing options,
//     element type and name stay; the history restarts at the mapped
//     structure, and what it held (its steps' edit types) becomes a note;
//   * the model definition stays: rules by block face, block, material, ids
//     are unchanged; boxes become the bounding box of their mapped corners,
//     spheres move their centre and scale their radius by the map's local
//     size change, "nearest" points are mapped; model rules of other parts
//     and the other parts themselves stay as they are (paths re-expressed
//     relative to the new project);
//   * CT-material settings stay, the image path re-expressed.
// It refuses (InputError naming the new surface) when the fit fails: a mean
// residual above max_mean_residual or a maximum above max_max_residual (both
// relative to the new surface's bounding-box diagonal), or an affine stretch
// outside [1 / max_stretch, max_stretch] (a different bone: a phalanx does
// not become a lunate by a mild stretch); a better mirror-image fit is named
// (a left against a right bone).
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>

#include "femesh/project/project_json.hpp"
#include "femesh/surface/register_surfaces.hpp"

namespace femesh {

struct RefitOptions {
  double scale = 1.0;  // of the new surface
  bool deform = false;
  double max_mean_residual = 0.03;  // x the new surface's bounding-box diagonal
  double max_max_residual = 0.15;
  double max_stretch = 1.6;
  RegistrationOptions registration;
};

struct RefitReport {
  std::string template_path, surface_path;
  Registration registration;
  std::size_t vertices_mapped = 0;
  std::size_t history_steps = 0;  // of the template
};

struct RefitResult {
  ProjectFile project;  // paths relative to the directory of `output_path` given
  RefitReport report;
};

// `output_path`: where the new project will be written (relative paths in it
// are made relative to its directory); empty: the current directory.
RefitResult refit_project(const std::filesystem::path& template_path,
                          const std::filesystem::path& surface_path, const RefitOptions& options,
                          const std::filesystem::path& output_path = {});

nlohmann::json to_json(const RefitReport& r);

}  // namespace femesh

// femesh info SURFACE : what a surface is and whether it can be meshed.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <optional>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/image/read_image.hpp"
#include "femesh/surface/diagnose_surface.hpp"
#include "femesh/surface/read_surface.hpp"
#include "label_map_cli.hpp"

namespace femesh::cli {
namespace {

struct InfoArgs {
  std::string surface;
  double scale = 1.0;
  bool labels = false;  // list an image's labels even if it does not look like a label map
  CommonFlags flags;
};

std::string yes_no(bool b) { return b ? "yes" : "no"; }

// femesh info IMAGE: the geometry in LPS and in RAS, and the value range.
void run_image_info(const InfoArgs& a) {
  const ImageReadResult r = read_image_with_report(a.surface);
  const CtImage& im = r.image;
  const auto [lo, hi] = std::minmax_element(im.values.begin(), im.values.end());
  auto geometry = [&](Frame f) {
    const Mat3 c = frame_change(Frame::lps, f);
    const Vec3 o = c * im.origin;
    const Mat3 d = c * im.direction;
    const Bounds b = im.physical_bounds();
    const Vec3 p = c * b.min, q = c * b.max;
    return nlohmann::json{
        {"origin", {o[0], o[1], o[2]}},
        {"direction",
         {{d(0, 0), d(0, 1), d(0, 2)}, {d(1, 0), d(1, 1), d(1, 2)}, {d(2, 0), d(2, 1), d(2, 2)}}},
        {"bounds",
         {{std::min(p[0], q[0]), std::min(p[1], q[1]), p[2]},
          {std::max(p[0], q[0]), std::max(p[1], q[1]), q[2]}}}};
  };
  nlohmann::json j{{"command", "info"},
                   {"file", a.surface},
                   {"format", r.format},
                   {"file_frame", frame_name(r.file_frame)},
                   {"dims", im.dims},
                   {"spacing", {im.spacing[0], im.spacing[1], im.spacing[2]}},
                   {"hu_range", {*lo, *hi}},
                   {"lps", geometry(Frame::lps)},
                   {"ras", geometry(Frame::ras)}};
  std::optional<LabelMapSummary> labels;  // a label map: label_map_cli.hpp
  if (a.labels) check_label_values(im, a.surface);
  if (a.labels || looks_like_label_map(im)) {
    labels = label_statistics(im);
    j["label_map"] = true;
    j["labels"] = labels_json(*labels);
    j["background_voxels"] = labels->background_voxels;
    j["voxel_volume"] = labels->voxel_volume;
  }
  if (a.flags.json) {
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("image        {} ({}, coordinates in {} by the format)\n", a.surface, r.format,
             frame_name(r.file_frame));
  fmt::print("voxels       {} x {} x {}\nspacing      {:.6g} x {:.6g} x {:.6g} mm\n", im.dims[0],
             im.dims[1], im.dims[2], im.spacing[0], im.spacing[1], im.spacing[2]);
  fmt::print("values       {:.6g} .. {:.6g}{}\n", *lo, *hi, labels ? " (labels)" : " HU");
  for (Frame f : {Frame::lps, Frame::ras}) {
    const nlohmann::json g = geometry(f);
    const auto& o = g["origin"];
    const auto& d = g["direction"];
    const auto& b = g["bounds"];
    fmt::print("{} origin   [{:.6g}, {:.6g}, {:.6g}] (centre of voxel 0,0,0)\n", frame_name(f),
               o[0].get<double>(), o[1].get<double>(), o[2].get<double>());
    for (int r = 0; r < 3; ++r) {
      fmt::print("{} dir {}    [{:.6g}, {:.6g}, {:.6g}]\n", frame_name(f), "xyz"[r],
                 d[r][0].get<double>(), d[r][1].get<double>(), d[r][2].get<double>());
    }
    fmt::print("{} bounds   [{:.6g}, {:.6g}, {:.6g}] .. [{:.6g}, {:.6g}, {:.6g}]\n", frame_name(f),
               b[0][0].get<double>(), b[0][1].get<double>(), b[0][2].get<double>(),
               b[1][0].get<double>(), b[1][1].get<double>(), b[1][2].get<double>());
  }
  if (labels) fmt::print("{}", label_table(*labels));
}

void run_info(const InfoArgs& a) {
  if (is_image_path(a.surface)) {
    run_image_info(a);
    return;
  }
  PhaseLog log = make_phase_log(a.flags);
  const LoadedSurface loaded =
      log.run("read surface", [&] { return read_surface(a.surface, {.scale = a.scale}); });
  const SurfaceDiagnosis d = log.run("diagnose", [&] { return diagnose_surface(loaded.surface); });
  if (a.flags.json) {
    nlohmann::json j = to_json(d);
    j["command"] = "info";
    j["file"] = a.surface;
    j["scale"] = a.scale;
    j["clean"] = clean_json(loaded.clean);
    j["phases"] = phases_json(log);
    std::cout << j.dump(2) << "\n";
    return;
  }
  const auto& c = loaded.clean;
  fmt::print("surface      {}\n", a.surface);
  fmt::print("triangles    {}\npoints       {}\n", d.num_triangles, d.num_points);
  fmt::print("cleaned      {} points welded, {} degenerate triangles dropped, {} polygons split\n",
             c.num_welded_points, c.num_dropped_triangles, c.num_split_polygons);
  fmt::print("closed       {} ({} boundary edges in {} loops)\n", yes_no(d.closed()),
             d.num_boundary_edges, d.num_boundary_loops);
  fmt::print("manifold     {} ({} non-manifold edges)\n", yes_no(d.manifold()),
             d.num_nonmanifold_edges);
  fmt::print("oriented     {} ({} inconsistent edges)\n", yes_no(d.orientation_consistent),
             d.num_inconsistent_edges);
  fmt::print("components   {}\n", d.num_components);
  fmt::print("area         {:.6g}\n", d.area);
  fmt::print("volume       {:.6g}{}\n", d.enclosed_volume,
             d.closed() ? "" : " (surface is open: approximate)");
  fmt::print("bounds       [{:.6g}, {:.6g}, {:.6g}] .. [{:.6g}, {:.6g}, {:.6g}]\n", d.bounds.min[0],
             d.bounds.min[1], d.bounds.min[2], d.bounds.max[0], d.bounds.max[1], d.bounds.max[2]);
  fmt::print("size         {:.6g} x {:.6g} x {:.6g}\n", d.bounds.size()[0], d.bounds.size()[1],
             d.bounds.size()[2]);
  fmt::print("units        {} ({})\n", d.units_guess, d.units_reason);
  const auto defects = d.defects();
  if (defects.empty()) {
    fmt::print("defects      none: ready to mesh\n");
  } else {
    for (const std::string& s : defects) fmt::print("defect       {}\n", s);
  }
}

}  // namespace

void register_info(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd =
      app.add_subcommand("info", "Describe a triangle surface: size, closedness, defects");
  cmd->add_option(
         "SURFACE", args->surface,
         "Surface file: .stl .obj .ply .vtk .vtp; or a CT image (.nii .nii.gz .mha .mhd "
         ".nrrd .nhdr, a DICOM folder): its geometry in LPS and RAS, and of a label map its "
         "labels")
      ->required();
  cmd->add_option("--scale", args->scale, "Multiply coordinates by S (1000: metres to mm)");
  cmd->add_flag("--labels", args->labels,
                "Of an image: list its labels (voxels, volume, bounds) even if it does not look "
                "like a label map (non-negative integers, at most 1000 of them); refuses "
                "non-integer values");
  add_common_flags(*cmd, args->flags);
  cmd->callback([args] { run_info(*args); });
}

}  // namespace femesh::cli

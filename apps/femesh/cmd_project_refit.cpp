// femesh project refit TEMPLATE.femesh.json --surface NEW -o NEW.femesh.json:
// a template's blocks and model re-fitted to a new subject's surface
// (project/refit_project.hpp, docs/batch.md).
#include "cmd_project_refit.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "femesh/core/error.hpp"
#include "femesh/project/refit_project.hpp"

namespace femesh::cli {
namespace {

namespace fs = std::filesystem;

struct RefitArgs {
  std::string templ;
  std::string surface;
  std::string output;
  RefitOptions options;
  bool force = false;
  CommonFlags flags;
};

void run_refit(const RefitArgs& a) {
  std::error_code ec;
  if (fs::exists(a.output, ec)) {
    if (fs::equivalent(a.output, a.templ, ec)) {
      throw InputError(a.output, "is the template; write the re-fitted project elsewhere");
    }
    if (!a.force) throw InputError(a.output, "exists; use --force to overwrite it");
  }
  const RefitResult r = refit_project(a.templ, a.surface, a.options, a.output);
  write_project(a.output, r.project);
  if (a.flags.json) {
    nlohmann::json j = {{"command", "project refit"}, {"project", a.output}};
    j["refit"] = to_json(r.report);
    std::cout << j.dump(2) << "\n";
    return;
  }
  const Registration& g = r.report.registration;
  fmt::print("{}: re-fitted {} to {}: scale {:.4g}, stretch {:.3f} {:.3f} {:.3f}{}\n", a.output,
             a.templ, a.surface, g.scale, g.stretch[0], g.stretch[1], g.stretch[2],
             g.map.tps_centres.empty() ? "" : ", thin-plate spline");
  fmt::print("residual: mean {:.4g}, max {:.4g} ({:.2f} % and {:.2f} % of the surface's size)\n",
             g.residual.mean, g.residual.max, 100 * g.residual.mean / g.target_size,
             100 * g.residual.max / g.target_size);
  fmt::print("{} block vertices mapped; model, parts and CT settings kept\n",
             r.report.vertices_mapped);
}

}  // namespace

void register_project_refit(CLI::App& project) {
  auto args = std::make_shared<RefitArgs>();
  CLI::App* cmd = project.add_subcommand(
      "refit", "Re-fit a template project (blocks, divisions, model) to a new subject's surface");
  cmd->add_option("TEMPLATE", args->templ, "Template project NAME.femesh.json (with a surface)")
      ->required();
  cmd->add_option("--surface", args->surface, "The new subject's surface")->required();
  cmd->add_option("--scale", args->options.scale, "Multiply the new surface's coordinates by S")
      ->capture_default_str();
  cmd->add_flag("--deform", args->options.deform,
                "After the affine fit, a smooth non-rigid map (thin-plate spline)");
  cmd->add_option("--max-residual", args->options.max_mean_residual,
                  "Refuse a mean residual above this fraction of the surface's size")
      ->capture_default_str();
  cmd->add_option("--max-stretch", args->options.max_stretch,
                  "Refuse an affine stretch beyond this factor (a different bone)")
      ->capture_default_str();
  cmd->add_option("-o,--output", args->output, "The new project file")->required();
  cmd->add_flag("--force", args->force, "Overwrite an existing output");
  add_common_flags(*cmd, args->flags);
  cmd->footer(
      "Then: femesh project build NEW.femesh.json -o new.inp\n"
      "Example: femesh project refit template.femesh.json --surface s2.stl --deform -o "
      "s2.femesh.json");
  cmd->callback([args] { run_refit(*args); });
}

}  // namespace femesh::cli

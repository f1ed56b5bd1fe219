// femesh stages: the meshing pipeline's stage table (femesh/mesh/pipeline_stages.hpp),
// as a list, as JSON, or as docs/pipeline.md's generated section.
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/mesh/pipeline_stages.hpp"

namespace femesh::cli {
namespace {

struct StagesArgs {
  bool markdown = false;
  CommonFlags flags;
};

nlohmann::json strings(const std::vector<std::string_view>& v) {
  nlohmann::json j = nlohmann::json::array();
  for (std::string_view s : v) j.push_back(s);
  return j;
}

void run_stages(const StagesArgs& a) {
  if (a.markdown) {
    std::cout << pipeline_stages_markdown();
  } else if (a.flags.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const PipelineStage& s : pipeline_stages()) {
      rows.push_back({{"stage", s.name},
                      {"method", stage_method_name(s.method)},
                      {"phases", strings(s.phases)},
                      {"code", s.code},
                      {"what", s.what},
                      {"why", s.why},
                      {"options", strings(s.options)},
                      {"report", strings(s.report)},
                      {"cost", s.cost}});
    }
    std::cout << rows.dump(2) << "\n";
  } else {
    for (const PipelineStage& s : pipeline_stages())
      fmt::print("{:<22} {:<6} {}\n", s.name, stage_method_name(s.method), s.what);
  }
}

}  // namespace

void register_stages(CLI::App& app) {
  auto args = std::make_shared<StagesArgs>();
  CLI::App* cmd = app.add_subcommand(
      "stages", "List the meshing pipeline's stages: what each does, its options and report");
  cmd->add_flag("--markdown", args->markdown, "As docs/pipeline.md's stage list");
  add_common_flags(*cmd, args->flags);
  cmd->callback([args] { run_stages(*args); });
}

}  // namespace femesh::cli

// femesh options: the meshing options table (femesh/project/meshing_option_table.hpp),
// as a list, as JSON, or as docs/options.md.
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/project/meshing_option_table.hpp"

namespace femesh::cli {
namespace {

struct OptionsArgs {
  bool markdown = false;
  CommonFlags flags;
};

void run_options(const OptionsArgs& a) {
  const MeshSurfaceOptions defaults;
  if (a.markdown) {
    std::cout << meshing_options_markdown();
  } else if (a.flags.json) {
    nlohmann::json rows = nlohmann::json::array();
    for (const MeshingOption& r : meshing_option_table()) {
      nlohmann::json j;
      j["key"] = r.key;
      j["flag"] = meshing_option_flag(r);
      j["scope"] = r.scope == OptionScope::block ? "block" : "meshing";
      j["default"] = r.get(defaults);
      j["help"] = r.help;
      if (!r.choices.empty()) j["choices"] = r.choices;
      rows.push_back(j);
    }
    std::cout << rows.dump(2) << "\n";
  } else {
    for (const MeshingOption& r : meshing_option_table()) {
      fmt::print("{:<18} {:<8} {:<12} {}\n", r.key,
                 r.scope == OptionScope::block ? "block" : "meshing", r.get(defaults).dump(),
                 r.help);
    }
  }
}

}  // namespace

void register_options(CLI::App& app) {
  auto args = std::make_shared<OptionsArgs>();
  CLI::App* cmd = app.add_subcommand(
      "options",
      "List the meshing options: flags of `femesh mesh`, keys of a project's \"meshing\"");
  cmd->add_flag("--markdown", args->markdown, "As docs/options.md");
  add_common_flags(*cmd, args->flags);
  cmd->callback([args] { run_options(*args); });
}

}  // namespace femesh::cli

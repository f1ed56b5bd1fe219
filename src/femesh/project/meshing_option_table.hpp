// The one table of meshing options.
//
// Every option that shapes a mesh is one row here: its name, type, bounds,
// help and how it reads and writes MeshSurfaceOptions. From this table come
//   - the CLI's flags of `femesh mesh` and `femesh project new` (`--guarded-smooth`
//     for the key `guarded_smooth`; a boolean also gets `--no-...`), with their
//     help and defaults (apps/femesh/meshing_flags.cpp),
//   - the keys of a project file's "meshing" object (the `meshing` rows),
//   - the `--json` echo of the options in effect ("options"),
//   - `femesh options` and docs/options.md (a test keeps the two equal),
// so a `femesh mesh` run can always be written as a project, and a wrong name
// anywhere is one error that lists the valid names.
//
// Rows are of two scopes. `block` rows choose and seed the automatic block
// (fit_block, block_divisions): `femesh mesh` and `femesh project new` take
// them, and a project stores their result (its blocks), not the row. `meshing`
// rows are the pipeline's: `femesh mesh` takes them, a project file keeps them
// in "meshing", and `project build`, `serve` and the Python API read them back.
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "femesh/mesh/mesh_surface.hpp"

namespace femesh {

enum class OptionType { boolean, integer, number, choice, text };
enum class OptionScope { block, meshing };

struct MeshingOption {
  std::string_view key;  // project-file key, snake_case; the flag is --key-with-dashes
  OptionType type;
  OptionScope scope;
  std::string_view help;
  std::string_view value_name = {};         // for --help: N, H, "N or I,J,K"
  std::vector<std::string_view> choices{};  // OptionType::choice
  // Bounds: inclusive for integer rows; open for number rows (a size must be
  // > 0), except min itself where min_allowed (a padding of 0).
  double min = 0, max = 0;
  bool min_allowed = false;
  std::vector<std::string_view> aliases{};  // more CLI flags: "--pillow"
  // Sets the option from a value already checked against type and bounds.
  void (*set)(MeshSurfaceOptions&, const nlohmann::json&) = nullptr;
  // The value in effect (null where unset, e.g. divisions when the size decides).
  nlohmann::json (*get)(const MeshSurfaceOptions&) = nullptr;
};

// Every row, in the order of --help and the docs.
std::span<const MeshingOption> meshing_option_table();

// The row named `key`, or null.
const MeshingOption* find_meshing_option(std::string_view key);

// The CLI flag of a row: "--" + key with '_' as '-'.
std::string meshing_option_flag(const MeshingOption& row);

// Applies `values` (an object of key -> value) to `options`. Each key must be
// a row of one of `scopes`; each value must have the row's type and bounds.
// Errors are InputError naming `where` + "/" + key (a JSON pointer's form, e.g.
// "p.femesh.json#/meshing/smooth") and, for an unknown key, listing the valid
// ones.
void apply_meshing_options(const nlohmann::json& values, MeshSurfaceOptions& options,
                           std::span<const OptionScope> scopes, const std::string& where);

// The value of every row of `scopes` in `options`, as an object (the --json echo).
nlohmann::json meshing_options_json(const MeshSurfaceOptions& options,
                                    std::span<const OptionScope> scopes);

// A project file's "meshing" object read into the pipeline's options (null or
// absent: the defaults). `where` prefixes the JSON pointer in errors.
MeshingOptions project_meshing_options(const nlohmann::json& meshing,
                                       const std::string& where = "");

// The table as Markdown: docs/options.md.
std::string meshing_options_markdown();

inline constexpr OptionScope kAllScopes[] = {OptionScope::block, OptionScope::meshing};
inline constexpr OptionScope kMeshingScope[] = {OptionScope::meshing};

}  // namespace femesh

// femesh project materials PROJECT --image CT --alpha A --beta B [options]
// [--part NAME] | --clear : a part's CT materials in the project file.
#pragma once

#include <CLI/CLI.hpp>

namespace femesh::cli {

// Registers the verb under `project`.
void register_project_materials(CLI::App& project);

}  // namespace femesh::cli

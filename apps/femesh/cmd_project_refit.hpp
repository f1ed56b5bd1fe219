// femesh project refit TEMPLATE --surface NEW -o NEW.femesh.json
#pragma once

#include <CLI/CLI.hpp>

namespace femesh::cli {

void register_project_refit(CLI::App& project);

}  // namespace femesh::cli

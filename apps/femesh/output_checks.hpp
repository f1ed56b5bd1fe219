// The CLI's check, before any work, that no output is an input or another
// output (core/distinct_files.hpp), with the inputs of each command named.
#pragma once

#include <string>
#include <vector>

#include "femesh/core/distinct_files.hpp"

namespace femesh::cli {

// Each path with the same role ("-o", "--skin").
std::vector<NamedFile> named_files(const std::vector<std::string>& paths, const std::string& role);

// A project file and the files it reads: each part's surface and CT image
// (resolved against the project's folder). Only the project if it cannot be
// read (its reader reports that, later, with the reason).
std::vector<NamedFile> project_inputs(const std::string& project);

// Throws InputError naming the output and the file it would overwrite.
void check_outputs_apart(const std::vector<NamedFile>& inputs,
                         const std::vector<NamedFile>& outputs);

}  // namespace femesh::cli

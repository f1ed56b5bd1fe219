// Checking an input path before a reader opens it, and reading one whole.
#pragma once

#include <filesystem>
#include <string>

namespace femesh {

// Throws InputError(path, reason) unless `path` is a regular file (a symbolic
// link to one is fine): "no such file", "is a directory", or "is not a regular
// file" for a FIFO, socket or device, which a reader would block on forever
// (a FIFO with no writer) or read without end (/dev/zero).
void check_input_file(const std::filesystem::path& path);

// The bytes of `path`, after check_input_file; InputError(path, "cannot read:
// <reason>") if it cannot be read.
std::string read_input_file(const std::filesystem::path& path);

}  // namespace femesh

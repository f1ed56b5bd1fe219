// Writing an output file so that a failure never leaves a partial file.
//
// The content goes to a temporary file in the same directory, which is renamed
// over the destination only once it is complete and flushed. Any failure
// (unwritable directory, full disk, an exception from the writer) removes the
// temporary file and throws InputError naming the destination.
#pragma once

#include <filesystem>
#include <functional>
#include <string>

namespace femesh {

// Calls write(temp_path) and renames temp_path to `path` if it returns.
// The writer may be any library (VTK, a stream): it only sees the temporary path.
void write_atomically(const std::filesystem::path& path,
                      const std::function<void(const std::filesystem::path& temp_path)>& write);

// Convenience: writes a whole buffer.
void write_file_atomically(const std::filesystem::path& path, std::string_view content);

// Throws InputError unless the directory of `path` exists and is writable:
// checked before long computations so a bad -o fails at once.
void check_writable(const std::filesystem::path& path);

}  // namespace femesh

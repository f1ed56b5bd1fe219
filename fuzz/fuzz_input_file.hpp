// What the file-reader fuzz targets share: the fuzzer's bytes as a file.
//
// The readers take paths (VTK's and GDCM's read files), so each input is
// written to a file in a private temporary folder and read from there. A
// reader may refuse the input (InputError) and must do nothing else: no
// crash, no sanitizer report, no other exception, no allocation beyond
// libFuzzer's -rss_limit_mb.
#pragma once

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

namespace femesh::fuzz {

inline const std::filesystem::path& work_dir() {
  static const std::filesystem::path dir = [] {
    auto d = std::filesystem::temp_directory_path() / ("femesh-fuzz-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
  }();
  return dir;
}

// Writes the input to work_dir()/name and returns its path.
inline std::filesystem::path input_file(const std::string& name, const std::uint8_t* data,
                                        std::size_t size) {
  const std::filesystem::path path = work_dir() / name;
  std::filesystem::create_directories(path.parent_path());
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  return path;
}

}  // namespace femesh::fuzz

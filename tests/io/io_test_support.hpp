// What the io tests share: a small perturbed hex grid with every provenance
// array (built by support/structured_hex_grid.hpp), a temporary directory,
// shared data paths and running meshio.
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

#include "femesh/core/hex_mesh.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh::test {

// An n x n x n grid of hexes of size ~`scale` around `offset`, node
// coordinates perturbed by random doubles (full 17-digit mantissas), two blocks
// (x < n/2 and the rest), boundary nodes marked on_surface.
inline HexMesh perturbed_grid(int n, unsigned seed, double scale = 1.0,
                              const Vec3& offset = Vec3::Zero()) {
  return structured_hex_grid(n, n, n,
                             {.cell_size = scale, .origin = offset, .jitter = 0.2, .seed = seed});
}

// A fresh directory under the system's temporary directory, removed at the end.
class TempDir {
 public:
  TempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("femesh-io-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  size_t num_entries() const {
    size_t n = 0;
    for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(path_)) ++n;
    return n;
  }

 private:
  std::filesystem::path path_;
};

inline std::filesystem::path shared_mesh(const std::string& name) {
  return std::filesystem::path(FEMESH_SHARED_DATA) / "meshes" / name;
}

inline std::string read_text(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

inline void write_text(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Runs a Python snippet with /usr/bin/python3; returns its exit status and
// fills `output` with stdout and stderr.
inline int run_python(const std::string& code, std::string& output) {
  TempDir dir;
  const auto script = dir / "script.py";
  write_text(script, code);
  const std::string cmd = "/usr/bin/python3 " + script.string() + " 2>&1";
  std::FILE* p = ::popen(cmd.c_str(), "r");
  if (p == nullptr) return -1;
  char buf[4096];
  output.clear();
  size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof(buf), p)) > 0) output.append(buf, n);
  const int status = ::pclose(p);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

inline bool have_meshio() {
  std::string out;
  return std::filesystem::exists("/usr/bin/python3") && run_python("import meshio\n", out) == 0;
}

}  // namespace femesh::test

#define FEMESH_SKIP_IF_MISSING(path) \
  if (!std::filesystem::exists(path)) GTEST_SKIP() << "shared test data missing: " << (path)

#include "femesh/core/atomic_write.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <random>

#include "femesh/core/error.hpp"

namespace femesh {
namespace fs = std::filesystem;

namespace {

fs::path parent_or_cwd(const fs::path& path) {
  fs::path dir = path.parent_path();
  return dir.empty() ? fs::path(".") : dir;
}

fs::path temporary_sibling(const fs::path& path) {
  std::random_device rd;
  const auto tag = std::to_string(::getpid()) + "-" + std::to_string(rd() % 1000000u);
  // Keep the extension last: some writers (VTK) look at it.
  return parent_or_cwd(path) /
         ("." + path.stem().string() + ".tmp-" + tag + path.extension().string());
}

}  // namespace

void check_writable(const fs::path& path) {
  const fs::path dir = parent_or_cwd(path);
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    throw InputError(path.string(), "cannot write: directory " + dir.string() + " does not exist");
  }
  if (::access(dir.c_str(), W_OK) != 0) {
    throw InputError(path.string(), "cannot write: directory " + dir.string() + " is not writable");
  }
  if (fs::is_directory(path, ec)) {
    throw InputError(path.string(), "cannot write: it is a directory");
  }
}

void write_atomically(const fs::path& path, const std::function<void(const fs::path&)>& write) {
  check_writable(path);
  const fs::path temp = temporary_sibling(path);
  try {
    write(temp);
    std::error_code ec;
    if (!fs::exists(temp, ec)) {
      throw InputError(path.string(), "cannot write: the writer produced no file");
    }
    fs::rename(temp, path, ec);
    if (ec) throw InputError(path.string(), "cannot write: " + ec.message());
  } catch (...) {
    std::error_code ec;
    fs::remove(temp, ec);
    throw;
  }
}

void write_file_atomically(const fs::path& path, std::string_view content) {
  write_atomically(path, [&](const fs::path& temp) {
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (f == nullptr) {
      throw InputError(path.string(), std::string("cannot write: ") + std::strerror(errno));
    }
    const size_t written = std::fwrite(content.data(), 1, content.size(), f);
    const bool flushed = std::fflush(f) == 0;
    const int saved_errno = errno;
    const bool closed = std::fclose(f) == 0;
    if (written != content.size() || !flushed || !closed) {
      throw InputError(path.string(), std::string("cannot write: ") + std::strerror(saved_errno));
    }
  });
}

}  // namespace femesh

#include "femesh/core/input_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "femesh/core/error.hpp"

namespace femesh {
namespace fs = std::filesystem;

void check_input_file(const fs::path& path) {
  std::error_code ec;
  const fs::file_status status = fs::status(path, ec);
  const std::string where = path.string();
  if (!fs::exists(status)) throw InputError(where, "no such file");
  if (fs::is_directory(status)) throw InputError(where, "is a directory, not a file");
  if (!fs::is_regular_file(status)) {
    throw InputError(where,
                     "is not a regular file (a FIFO, socket or device): refused, since "
                     "reading it could block or never end");
  }
}

std::string read_input_file(const fs::path& path) {
  check_input_file(path);
  std::FILE* f = std::fopen(path.c_str(), "rb");
  if (f == nullptr) {
    throw InputError(path.string(), std::string("cannot read: ") + std::strerror(errno));
  }
  std::string text;
  char buf[1 << 16];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof(buf), f)) > 0) text.append(buf, n);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  if (failed) throw InputError(path.string(), "cannot read: I/O error");
  return text;
}

}  // namespace femesh

// Writing text chunks to a file atomically; see text_chunks.hpp.
#include "femesh/io/text_chunks.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"

namespace femesh {

std::size_t text_size(const TextChunks& chunks) {
  std::size_t n = 0;
  for (const std::string& c : chunks) n += c.size();
  return n;
}

void write_text_chunks(const std::filesystem::path& path, const TextChunks& chunks) {
  // The chunks go to the file one after another: no second copy of the text.
  write_atomically(path, [&](const std::filesystem::path& temp) {
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (f == nullptr) {
      throw InputError(path.string(), std::string("cannot write: ") + std::strerror(errno));
    }
    bool ok = true;
    for (const std::string& c : chunks) {
      if (ok && std::fwrite(c.data(), 1, c.size(), f) != c.size()) ok = false;
    }
    ok = std::fflush(f) == 0 && ok;
    const int saved_errno = errno;
    ok = std::fclose(f) == 0 && ok;
    if (!ok) {
      throw InputError(path.string(), std::string("cannot write: ") + std::strerror(saved_errno));
    }
  });
}

}  // namespace femesh

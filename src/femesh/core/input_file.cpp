#include "femesh/core/input_file.hpp"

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

}  // namespace femesh

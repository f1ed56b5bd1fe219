#include "femesh/core/distinct_files.hpp"

#include <sys/stat.h>

#include <optional>

#include "femesh/core/error.hpp"

namespace femesh {
namespace fs = std::filesystem;

namespace {

// What identifies a file: device and inode if it exists, else its path.
struct FileIdentity {
  std::optional<std::pair<dev_t, ino_t>> node;
  fs::path normalized;
};

FileIdentity identity_of(const fs::path& path) {
  FileIdentity id;
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    id.node = std::make_pair(st.st_dev, st.st_ino);
    return id;
  }
  std::error_code ec;
  fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
  if (ec) p = fs::absolute(path, ec);
  id.normalized = p.lexically_normal();
  return id;
}

bool same_identity(const FileIdentity& a, const FileIdentity& b) {
  if (a.node || b.node) return a.node == b.node;
  return a.normalized == b.normalized;
}

}  // namespace

bool same_file(const fs::path& a, const fs::path& b) {
  return same_identity(identity_of(a), identity_of(b));
}

void check_distinct_files(const std::vector<NamedFile>& inputs,
                          const std::vector<NamedFile>& outputs) {
  std::vector<std::pair<FileIdentity, const NamedFile*>> seen;
  for (const NamedFile& in : inputs) {
    if (!in.path.empty()) seen.emplace_back(identity_of(in.path), &in);
  }
  const std::size_t num_inputs = seen.size();
  for (const NamedFile& out : outputs) {
    if (out.path.empty()) continue;
    FileIdentity id = identity_of(out.path);
    for (std::size_t k = 0; k < seen.size(); ++k) {
      if (!same_identity(id, seen[k].first)) continue;
      const NamedFile& other = *seen[k].second;
      const bool is_input = k < num_inputs;
      throw InputError(out.path.string(),
                       (out.role.empty() ? std::string("this output") : out.role) +
                           " is the same file as " + other.role + " " + other.path.string() +
                           (is_input ? "; writing it would destroy that input"
                                     : "; each output needs a file of its own") +
                           " (nothing was written)");
    }
    seen.emplace_back(std::move(id), &out);
  }
}

}  // namespace femesh

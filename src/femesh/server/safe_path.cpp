// See safe_path.hpp.
#include "femesh/server/safe_path.hpp"

#include <algorithm>
#include <vector>

#include "femesh/core/error.hpp"

namespace femesh {

namespace fs = std::filesystem;

fs::path canonical_directory(const fs::path& dir, const std::string& where) {
  std::error_code ec;
  const fs::path c = fs::canonical(dir.empty() ? fs::path(".") : dir, ec);
  if (ec) throw InputError(where, dir.string() + ": " + ec.message());
  if (!fs::is_directory(c, ec)) throw InputError(where, dir.string() + ": not a directory");
  return c;
}

bool is_within(const fs::path& root, const fs::path& path) {
  // Component-wise prefix test; a trailing "" component (from "dir/") is ignored.
  auto components = [](const fs::path& p) {
    std::vector<fs::path> out;
    for (const fs::path& c : p) {
      if (!c.empty()) out.push_back(c);
    }
    return out;
  };
  const std::vector<fs::path> r = components(root), p = components(path);
  return p.size() >= r.size() && std::equal(r.begin(), r.end(), p.begin());
}

fs::path resolve_under_root(const fs::path& root, const std::string& relative,
                            const std::string& where) {
  if (relative.empty()) throw InputError(where, "is empty; give a path relative to the root");
  if (relative.find('\0') != std::string::npos) {
    throw InputError(where, "contains a NUL character");
  }
  const fs::path given(relative);
  if (given.is_absolute() || given.has_root_name() || given.has_root_directory()) {
    throw InputError(where, "\"" + relative + "\" is absolute; give a path relative to the root");
  }
  auto refuse = [&](const std::string& why) -> fs::path {
    throw InputError(where, "\"" + relative + "\" " + why);
  };
  // Lexically first: ".." climbing above the root is refused whatever exists.
  const fs::path lexical = (root / given).lexically_normal();
  if (!is_within(root, lexical)) return refuse("is outside the root folder");
  // Then through the file system: every symbolic link along the path must
  // resolve (no dangling link) and the result must stay inside.
  fs::path prefix = root;
  for (const fs::path& c : lexical.lexically_relative(root)) {
    if (c.empty() || c == ".") continue;
    prefix /= c;
    std::error_code ec;
    const fs::file_status st = fs::symlink_status(prefix, ec);
    if (ec || !fs::exists(st)) break;  // the rest does not exist yet
    if (fs::is_symlink(st) && !fs::exists(prefix, ec)) {
      return refuse("goes through a symbolic link that points nowhere");
    }
  }
  std::error_code ec;
  const fs::path resolved = fs::weakly_canonical(lexical, ec);
  if (ec) return refuse("cannot be resolved: " + ec.message());
  if (!is_within(root, resolved)) {
    return refuse("leads outside the root folder (through a symbolic link)");
  }
  if (resolved == root) return refuse("is the root folder itself, not a file");
  return resolved;
}

std::string relative_to_root(const fs::path& root, const fs::path& path) {
  if (!is_within(root, path)) return path.string();
  const fs::path rel = path.lexically_relative(root);
  return rel.empty() ? std::string(".") : rel.string();
}

}  // namespace femesh

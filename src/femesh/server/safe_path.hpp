// Paths a client names, confined to the server's root folder.
//
// The editor's server reads and writes files only under one root (`femesh
// serve --root DIR`, by default the project's folder). A request names a file
// by a path relative to that root; resolve_under_root turns it into an
// absolute path and refuses, with InputError(where, reason), anything that
// would reach outside:
//   - an empty path, or one with a NUL character;
//   - an absolute path ("/etc/passwd");
//   - ".." components that climb above the root ("../x", "a/../../x");
//   - a symbolic link (anywhere along the path) that leads out of the root,
//     or one that points nowhere (writing through it could create its target
//     anywhere).
// "a/../b" stays inside and is accepted as "b". The check is done on the
// resolved path (std::filesystem::weakly_canonical: symbolic links of the
// existing part followed, the rest normalized) compared with the canonical
// root component by component, so "/root-other" is not taken for inside
// "/root". A file may not exist yet (the destination of a save).
//
// Limit: a check, then a use; a local user who can swap a directory for a
// symbolic link between the two is not defended against (the server is a
// single user's tool on their own machine).
#pragma once

#include <filesystem>
#include <string>

namespace femesh {

// The canonical form of an existing directory; throws InputError(where, ...)
// if it does not exist or is not a directory.
std::filesystem::path canonical_directory(const std::filesystem::path& dir,
                                          const std::string& where = "--root");

// True if `path` equals `root` or lies below it, comparing whole components of
// the two (both should be absolute and normalized: canonical / weakly_canonical).
bool is_within(const std::filesystem::path& root, const std::filesystem::path& path);

// `relative` resolved under `root` (canonical_directory's result): an absolute,
// normalized path inside root, or InputError(where, reason) as listed above.
std::filesystem::path resolve_under_root(const std::filesystem::path& root,
                                         const std::string& relative,
                                         const std::string& where = "path");

// `path` (absolute) as a path relative to root, for messages and replies; the
// absolute path itself if it is not inside.
std::string relative_to_root(const std::filesystem::path& root, const std::filesystem::path& path);

}  // namespace femesh

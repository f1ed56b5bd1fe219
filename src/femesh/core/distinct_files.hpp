// Refusing, before any work, an output that is an input or another output.
//
// `femesh mesh s.stl -o x.inp --skin s.stl` would replace the surface with its
// skin, `quality q.vtu --report q.vtu` the mesh with HTML. Every command that
// writes files names its inputs and outputs here first. Two paths are the same
// file if both exist and have the same device and inode (so hard links and
// symbolic links are seen through), or if neither exists and their absolute,
// normalized paths, with symbolic links in the existing part resolved, are
// equal.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace femesh {

struct NamedFile {
  std::filesystem::path path;
  std::string role;  // how the user named it: "the surface", "--skin", "-o"
};

// Throws InputError(output path, "is the same file as <role> <path>; ...") for
// the first output that is an input or an earlier output. Empty paths are
// skipped (an option not given).
void check_distinct_files(const std::vector<NamedFile>& inputs,
                          const std::vector<NamedFile>& outputs);

// Whether two paths name the same file, as above.
bool same_file(const std::filesystem::path& a, const std::filesystem::path& b);

}  // namespace femesh

// resolve_under_root: inside is accepted, every way out is refused.
#include "femesh/server/safe_path.hpp"

#include <gtest/gtest.h>

#include "femesh/core/error.hpp"
#include "server_test_support.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;
using test::ServerTempDir;

TEST(ServerSafePath, InsideIsAccepted) {
  ServerTempDir dir;
  const fs::path root = canonical_directory(dir.root());
  fs::create_directories(root / "a" / "b");
  fs::create_directory_symlink(root / "a" / "b", root / "inner");
  EXPECT_EQ(resolve_under_root(root, "p.femesh.json"), root / "p.femesh.json");
  EXPECT_EQ(resolve_under_root(root, "a/b/p.inp"), root / "a" / "b" / "p.inp");
  EXPECT_EQ(resolve_under_root(root, "a/../p.inp"), root / "p.inp");
  EXPECT_EQ(resolve_under_root(root, "./a//b/p.inp"), root / "a" / "b" / "p.inp");
  EXPECT_EQ(resolve_under_root(root, "inner/p.inp"), root / "a" / "b" / "p.inp");
  EXPECT_EQ(resolve_under_root(root, "new/folder/p.inp"), root / "new" / "folder" / "p.inp");
  EXPECT_EQ(relative_to_root(root, root / "a" / "p.inp"), "a/p.inp");
}

TEST(ServerSafePath, EveryWayOutIsRefused) {
  ServerTempDir dir;
  const fs::path root = canonical_directory(dir.root());
  fs::create_directories(dir.outside() / "elsewhere");
  fs::create_directories(dir.outside() / "root-other");
  fs::create_directory_symlink(dir.outside() / "elsewhere", root / "out");
  fs::create_symlink(dir.outside() / "nothing.inp", root / "dangling.inp");
  fs::create_symlink("/etc/passwd", root / "passwd");
  const std::vector<std::string> bads = {"",
                                         "/etc/passwd",
                                         "../x",
                                         "..",
                                         ".",
                                         "a/../../x",
                                         "./../x",
                                         "out/x",
                                         "out",
                                         "dangling.inp",
                                         "passwd",
                                         "../root-other/x",
                                         "a/b/../../../x",
                                         std::string("a\0b", 3)};
  for (const std::string& bad : bads) {
    try {
      const fs::path p = resolve_under_root(root, bad, "path");
      ADD_FAILURE() << "\"" << bad << "\" resolved to " << p;
    } catch (const InputError& e) {
      EXPECT_EQ(e.where(), "path");
    }
  }
  EXPECT_THROW(canonical_directory(dir.outside() / "none"), InputError);
}

TEST(ServerSafePath, WithinComparesWholeComponents) {
  EXPECT_TRUE(is_within("/a/b", "/a/b"));
  EXPECT_TRUE(is_within("/a/b", "/a/b/c"));
  EXPECT_TRUE(is_within("/a/b/", "/a/b/c"));
  EXPECT_FALSE(is_within("/a/b", "/a/bc"));
  EXPECT_FALSE(is_within("/a/b", "/a"));
  EXPECT_FALSE(is_within("/a/b", "/x/a/b"));
}

}  // namespace
}  // namespace femesh

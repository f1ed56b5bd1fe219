// Interrupted writes leave no hidden temporary file: one killed by SIGTERM
// removes its own, and one killed by SIGKILL has its removed by the next
// write of the same file.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <csignal>
#include <fstream>

#include "femesh/core/atomic_write.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::path(::testing::TempDir()) / ("femesh_atomic_" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

int count_temps(const fs::path& dir) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    n += e.path().filename().string().find(".tmp-") != std::string::npos;
  }
  return n;
}

// A child that starts writing dir/out.inp and is killed by `signal` in the
// middle; returns once it is gone.
void interrupted_write(const fs::path& dir, int signal) {
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    write_atomically(dir / "out.inp", [&](const fs::path& temp) {
      std::ofstream(temp) << "half a mesh";
      ::raise(signal);
      ::pause();
    });
    ::_exit(0);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(child, &status, 0), child);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), signal);
}

TEST(AtomicWriteCleanup, SigtermRemovesTheTemporaryFile) {
  const fs::path dir = fresh_dir("sigterm");
  interrupted_write(dir, SIGTERM);
  EXPECT_EQ(count_temps(dir), 0);
  EXPECT_FALSE(fs::exists(dir / "out.inp"));
  fs::remove_all(dir);
}

TEST(AtomicWriteCleanup, AStaleTemporaryFileIsRemovedByTheNextWrite) {
  const fs::path dir = fresh_dir("sigkill");
  interrupted_write(dir, SIGKILL);  // no handler runs: the file stays ...
  EXPECT_EQ(count_temps(dir), 1);
  // ... and one of a process still alive (ours) is not touched.
  const fs::path live = dir / (".out.tmp-" + std::to_string(::getpid()) + "-7.inp");
  std::ofstream(live) << "being written";
  write_file_atomically(dir / "out.inp", "a whole mesh\n");
  EXPECT_EQ(count_temps(dir), 1);
  EXPECT_TRUE(fs::exists(live));
  std::ifstream in(dir / "out.inp");
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "a whole mesh");
  fs::remove_all(dir);
}

}  // namespace
}  // namespace femesh

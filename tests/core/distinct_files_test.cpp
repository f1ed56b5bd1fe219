// check_distinct_files: an output that is an input, or another output, is
// refused whatever path names it (links, "./", "..").
#include "femesh/core/distinct_files.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>

#include "femesh/core/error.hpp"
#include "femesh/core/input_file.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;

class Dir : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = fs::path(::testing::TempDir()) / ("femesh_core_" + std::string(info->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "sub");
    std::ofstream(dir_ / "in.stl") << "solid x\nendsolid x\n";
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

std::string refusal(const std::vector<NamedFile>& in, const std::vector<NamedFile>& out) {
  try {
    check_distinct_files(in, out);
  } catch (const InputError& e) {
    return e.what();
  }
  return {};
}

TEST_F(Dir, AnOutputThatIsAnInputIsRefusedByAnyName) {
  const std::vector<NamedFile> in = {{dir_ / "in.stl", "the surface"}};
  fs::create_symlink(dir_ / "in.stl", dir_ / "soft.inp");
  fs::create_hard_link(dir_ / "in.stl", dir_ / "hard.inp");
  for (const fs::path& out : {dir_ / "in.stl", dir_ / "sub" / ".." / "in.stl",
                              dir_ / "." / "in.stl", dir_ / "soft.inp", dir_ / "hard.inp"}) {
    const std::string m = refusal(in, {{out, "--skin"}});
    EXPECT_NE(m.find("--skin is the same file as the surface"), std::string::npos) << out << m;
    EXPECT_EQ(m.rfind(out.string(), 0), 0u) << "names the output first: " << m;
  }
  EXPECT_EQ(refusal(in, {{dir_ / "out.inp", "-o"}}), "");
  EXPECT_EQ(refusal(in, {{"", "--report"}}), "");  // not given
}

TEST_F(Dir, TwoOutputsThatAreOneFileAreRefusedBeforeEitherExists) {
  const std::string m =
      refusal({}, {{dir_ / "a.inp", "-o"}, {dir_ / "sub" / ".." / "a.inp", "--skin"}});
  EXPECT_NE(m.find("--skin is the same file as -o"), std::string::npos) << m;
  EXPECT_FALSE(fs::exists(dir_ / "a.inp"));
  // Through a linked folder too.
  fs::create_directory_symlink(dir_ / "sub", dir_ / "linked");
  EXPECT_NE(refusal({}, {{dir_ / "sub" / "b.vtu", "-o"}, {dir_ / "linked" / "b.vtu", "-o"}}), "");
  EXPECT_EQ(refusal({}, {{dir_ / "a.inp", "-o"}, {dir_ / "a.vtu", "-o"}}), "");
  EXPECT_TRUE(same_file(dir_ / "in.stl", dir_ / "sub/../in.stl"));
  EXPECT_FALSE(same_file(dir_ / "in.stl", dir_ / "a.inp"));
}

TEST_F(Dir, AFifoIsNotAnInputFile) {
  ASSERT_EQ(::mkfifo((dir_ / "pipe.stl").c_str(), 0600), 0);
  try {
    check_input_file(dir_ / "pipe.stl");
    ADD_FAILURE() << "a FIFO was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), (dir_ / "pipe.stl").string());
    EXPECT_NE(e.reason().find("not a regular file"), std::string::npos);
  }
  EXPECT_NO_THROW(check_input_file(dir_ / "in.stl"));
  EXPECT_THROW(check_input_file(dir_ / "sub"), InputError);
  EXPECT_THROW(check_input_file(dir_ / "none.stl"), InputError);
}

}  // namespace
}  // namespace femesh

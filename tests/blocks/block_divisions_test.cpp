#include "femesh/blocks/block_divisions.hpp"

#include <gtest/gtest.h>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

BlockCorners box(const Vec3& size) {
  BlockCorners c;
  for (int i = 0; i < 8; ++i) {
    for (int a = 0; a < 3; ++a) c[i][a] = hex::kCornerUvw[i][a] * size[a];
  }
  return c;
}

TEST(BlocksDivisions, ParsesOneOrThreeNumbers) {
  EXPECT_EQ(parse_divisions("7"), (Divisions{7, 7, 7}));
  EXPECT_EQ(parse_divisions("2,3,4"), (Divisions{2, 3, 4}));
  for (const char* bad : {"", "0", "-2", "2,3", "2,,3", "a", "2,3,4,5", "3.5", "9999999999"}) {
    EXPECT_THROW(parse_divisions(bad), InputError) << bad;
  }
}

TEST(BlocksDivisions, ElementSizeGivesCeilOfLengthOverSize) {
  const Divisions d = block_divisions(box({10, 4.5, 1}), {.element_size = 1.0});
  EXPECT_EQ(d, (Divisions{10, 5, 1}));
}

TEST(BlocksDivisions, DefaultAimsAtTheDefaultCount) {
  const Divisions d = block_divisions(box({40, 10, 10}), {});
  const double n = double(d[0]) * d[1] * d[2];
  EXPECT_GT(n, 8000 * 0.8);
  EXPECT_LT(n, 8000 * 1.5);
}

TEST(BlocksDivisions, RefusesAbsurdCountsBeforeAllocating) {
  SeedOptions o{.divisions = Divisions{1000, 1000, 1000}};
  try {
    block_divisions(box({1, 1, 1}), o);
    FAIL() << "expected an InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("over the limit"), std::string::npos) << e.what();
  }
  EXPECT_THROW(block_divisions(box({1, 1, 1}), {.element_size = 0.0}), InputError);
  EXPECT_THROW(block_divisions(box({1, 1, 1}), {.element_size = -1.0}), InputError);
  EXPECT_THROW(block_divisions(box({1, 1, 1}), {.element_size = 1e-9}), InputError);
}

}  // namespace
}  // namespace femesh

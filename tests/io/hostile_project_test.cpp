// Project files made to mislead or exhaust the reader (issue 20): an unknown
// key inside a vertex, block or seed is refused (it used to be dropped), and
// an id far beyond the entries listed cannot make a tiny file allocate
// gigabytes.
#include <gtest/gtest.h>

#include "../blocks/block_test_support.hpp"
#include "femesh/core/error.hpp"
#include "femesh/project/project_json.hpp"
#include "io_test_support.hpp"

namespace femesh {
namespace {

std::string where_refused(const nlohmann::json& j) {
  try {
    (void)project_from_json(j, "p");
  } catch (const InputError& e) {
    return e.where();
  }
  return "accepted";
}

nlohmann::json two_blocks() {
  ProjectFile p;
  p.name = "blocks";
  p.history = History(test::block_grid(2, 1, 1, 2));
  return to_json(p);
}

TEST(IoHostileProject, UnknownKeysInsideVerticesBlocksAndSeedsAreRefused) {
  const nlohmann::json good = two_blocks();
  ASSERT_EQ(where_refused(good), "accepted");
  nlohmann::json j = good;
  j["parts"][0]["blocks"]["vertices"][2]["lockd"] = true;
  EXPECT_EQ(where_refused(j), "p#/parts/0/blocks/vertices/2/lockd");
  j = good;
  j["parts"][0]["blocks"]["blocks"][1]["colour"] = "red";
  EXPECT_EQ(where_refused(j), "p#/parts/0/blocks/blocks/1/colour");
  j = good;
  ASSERT_FALSE(j["parts"][0]["blocks"]["seeds"].empty());
  j["parts"][0]["blocks"]["seeds"][0]["grade"] = 2;
  EXPECT_EQ(where_refused(j), "p#/parts/0/blocks/seeds/0/grade");
}

TEST(IoHostileProject, AnIdFarBeyondTheEntriesIsRefused) {
  nlohmann::json j = two_blocks();
  j["parts"][0]["blocks"]["vertices"][0]["id"] = 99'000'000;  // 4 GB of slots
  EXPECT_EQ(where_refused(j), "p#/parts/0/blocks/vertices/0/id");
  j = two_blocks();
  j["parts"][0]["blocks"]["blocks"][0]["id"] = 50'000'000;
  EXPECT_EQ(where_refused(j), "p#/parts/0/blocks/blocks/0/id");
}

}  // namespace
}  // namespace femesh

// Whether the tests run under AddressSanitizer + UndefinedBehaviorSanitizer
// (`make sanitize` sets FEMESH_TEST_SANITIZED=1). The sanitized build runs
// 10 to 50 times slower than Release, so the whole-pipeline tests run there a
// smaller but real case (fewer hexes, one row per distinct code path) and
// check what holds at any size (validity, topology, distances, the layer's
// promise) instead of the figures they pin for the Release build's defaults.
// Python tests: fe_testing.SANITIZED.
#pragma once

#include <cstdint>
#include <cstdlib>
#include <string_view>

namespace femesh::test {

inline bool sanitized_run() {
  const char* v = std::getenv("FEMESH_TEST_SANITIZED");
  return v != nullptr && std::string_view(v) != "" && std::string_view(v) != "0";
}

// The hexes the default-size pipeline tests aim at under the sanitizers
// (SeedOptions::default_num_hexes; the default is 8000): a quarter, so each
// block edge has about 0.63 times its default divisions.
inline constexpr std::int64_t kSanitizedDefaultNumHexes = 2000;

}  // namespace femesh::test

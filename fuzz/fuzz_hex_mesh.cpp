// libFuzzer target: read_hex_mesh on a file of the fuzzer's bytes (legacy .vtk, .inp).
// Built once per format (FEMESH_FUZZ_FORMAT, fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <string>

#include "femesh/core/error.hpp"
#include "femesh/io/read_hex_mesh.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string format = FEMESH_FUZZ_FORMAT;
  try {
    (void)femesh::read_hex_mesh(femesh::fuzz::input_file("input." + format, data, size));
  } catch (const femesh::InputError&) {
    // refused, as it should be
  }
  return 0;
}

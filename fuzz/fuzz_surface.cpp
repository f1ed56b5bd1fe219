// libFuzzer target: read_surface on a file of the fuzzer's bytes (.stl, .obj, .ply, .vtk, .vtp).
// Built once per format (FEMESH_FUZZ_FORMAT, fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <string>

#include "femesh/core/error.hpp"
#include "femesh/surface/read_surface.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string format = FEMESH_FUZZ_FORMAT;
  try {
    (void)femesh::read_surface(femesh::fuzz::input_file("input." + format, data, size));
  } catch (const femesh::InputError&) {
    // refused, as it should be
  }
  return 0;
}

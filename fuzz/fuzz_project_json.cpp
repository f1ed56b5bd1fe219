// libFuzzer target: read_project, the project file reader (JSON text to
// ProjectFile), on a file of the fuzzer's bytes. A malformed project may be
// refused (InputError) and must do nothing else; what is read must write back.
#include <cstddef>
#include <cstdint>

#include "femesh/core/error.hpp"
#include "femesh/project/project_json.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const femesh::ProjectFile p =
        femesh::read_project(femesh::fuzz::input_file("input.femesh.json", data, size));
    (void)femesh::to_json(p).dump();
  } catch (const femesh::InputError&) {
  }
  return 0;
}

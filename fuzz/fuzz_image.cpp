// libFuzzer target: read_image on a file of the fuzzer's bytes (.nii, .mha, .nrrd; a DICOM folder
// of one file). Built once per format (FEMESH_FUZZ_FORMAT, fuzz/CMakeLists.txt).
#include <cstddef>
#include <cstdint>
#include <string>

#include "femesh/core/error.hpp"
#include "femesh/image/read_image.hpp"
#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string format = FEMESH_FUZZ_FORMAT;
  try {
    if (format == "dcm") {
      // The DICOM series reader on a folder of one file: its per-file parse.
      const auto file = femesh::fuzz::input_file("dicom/slice.dcm", data, size);
      (void)femesh::read_image_with_report(file.parent_path(), {});
    } else {
      (void)femesh::read_image_with_report(femesh::fuzz::input_file("input." + format, data, size),
                                           {});
    }
  } catch (const femesh::InputError&) {
    // refused, as it should be
  }
  return 0;
}

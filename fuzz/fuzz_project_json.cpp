// libFuzzer target: the project file's JSON (project_from_json), from bytes.
// A malformed project may be refused (InputError, or nlohmann's parse error
// for text that is not JSON at all, as read_project reports it) and must do
// nothing else.
#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>

#include "femesh/core/error.hpp"
#include "femesh/project/project_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const nlohmann::json j = nlohmann::json::parse(data, data + size, nullptr, false);
  if (j.is_discarded()) return 0;
  try {
    const femesh::ProjectFile p = femesh::project_from_json(j, "fuzz");
    (void)femesh::to_json(p).dump();  // what was read can be written back
  } catch (const femesh::InputError&) {
  }
  return 0;
}

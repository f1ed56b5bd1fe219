// See meshing_keywords.hpp.
#include "femesh/project/meshing_keywords.hpp"

#include <string>

#include "femesh/core/error.hpp"

namespace femesh {

void apply_meshing_keywords(const nlohmann::json& keywords, MeshSurfaceOptions& options,
                            std::span<const OptionScope> scopes) {
  // The table names "<where>/KEY" for a non-empty where: the keyword is KEY.
  static const std::string where = "#";
  try {
    apply_meshing_options(keywords, options, scopes, where);
  } catch (const InputError& e) {
    std::string name = e.where();
    if (name.rfind(where + "/", 0) == 0) name = name.substr(where.size() + 1);
    throw InputError(name == where ? "options" : name, e.reason());
  }
}

}  // namespace femesh

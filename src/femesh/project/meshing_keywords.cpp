// See meshing_keywords.hpp.
#include "femesh/project/meshing_keywords.hpp"

#include <string>

#include "femesh/core/error.hpp"
#include "femesh/project/build_project.hpp"

namespace femesh {

MeshingOptions meshing_options_from_keywords(const nlohmann::json& keywords) {
  try {
    return project_meshing_options(keywords, "");
  } catch (const InputError& e) {
    // project_meshing_options names "#/meshing/KEY": the keyword is KEY.
    static const std::string prefix = "#/meshing/";
    std::string where = e.where();
    if (where.rfind(prefix, 0) == 0) where = where.substr(prefix.size());
    throw InputError(where.empty() ? "options" : where, e.reason());
  }
}

}  // namespace femesh

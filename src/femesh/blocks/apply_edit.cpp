// See apply_edit.hpp.
#include "femesh/blocks/apply_edit.hpp"

#include "femesh/blocks/check_block_structure.hpp"
#include "femesh/blocks/edge_chains.hpp"
#include "femesh/blocks/extrude_face.hpp"
#include "femesh/blocks/mirror_blocks.hpp"
#include "femesh/blocks/move_edits.hpp"
#include "femesh/blocks/ogrid.hpp"
#include "femesh/blocks/set_chain_seeds.hpp"
#include "femesh/blocks/split_block.hpp"
#include "femesh/core/error.hpp"

namespace femesh {

std::string edit_type_name(const Edit& edit) {
  static constexpr const char* kNames[] = {
      "move_vertex",  "move_edge",    "move_face", "lock_vertex", "unlock_vertex", "split_block",
      "extrude_face", "delete_block", "mirror",    "ogrid",       "set_divisions", "set_grading"};
  static_assert(std::size(kNames) == std::variant_size_v<Edit>);
  return kNames[edit.index()];
}

BlockStructure apply(const BlockStructure& s, const Edit& edit) {
  BlockStructure out = std::visit([&s](const auto& e) { return edit_structure(s, e); }, edit);
  fill_chain_seeds(out);
  out.trim_tail();
  const auto after = check_block_structure(out);
  if (!is_valid(after) && is_valid(check_block_structure(s))) {
    for (const Diagnostic& d : after) {
      if (d.severity == Severity::error) {
        throw InputError(edit_type_name(edit),
                         "refused: it would leave " + d.item + " " + d.message);
      }
    }
  }
  return out;
}

}  // namespace femesh

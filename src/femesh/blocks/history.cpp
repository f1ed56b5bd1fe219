// See history.hpp.
#include "femesh/blocks/history.hpp"

#include "femesh/blocks/apply_edit.hpp"
#include "femesh/core/error.hpp"

namespace femesh {

History::History(std::vector<BlockStructure> states, std::vector<HistoryStep> steps, size_t cursor)
    : states_(std::move(states)), steps_(std::move(steps)), cursor_(cursor) {
  if (states_.size() != steps_.size() + 1) {
    throw InputError("history", "has " + std::to_string(states_.size()) + " states for " +
                                    std::to_string(steps_.size()) +
                                    " steps; it needs one state more than steps");
  }
  if (cursor_ >= states_.size()) {
    throw InputError("history", "cursor " + std::to_string(cursor_) + " is beyond the last state " +
                                    std::to_string(states_.size() - 1));
  }
}

void History::apply(const Edit& edit, const std::string& gesture) {
  BlockStructure next = femesh::apply(current(), edit);  // may throw: nothing changed yet
  const bool merge = !gesture.empty() && cursor_ > 0 && cursor_ == states_.size() - 1 &&
                     steps_[cursor_ - 1].gesture == gesture;
  states_.resize(cursor_ + 1);
  steps_.resize(cursor_);
  if (merge) {
    states_.back() = std::move(next);
    steps_.back().edits.push_back(edit);
    return;
  }
  states_.push_back(std::move(next));
  steps_.push_back(HistoryStep{{edit}, gesture});
  cursor_ = states_.size() - 1;
}

void History::undo() {
  if (!can_undo()) throw InputError("undo", "nothing to undo");
  --cursor_;
}

void History::redo() {
  if (!can_redo()) throw InputError("redo", "nothing to redo");
  ++cursor_;
}

}  // namespace femesh

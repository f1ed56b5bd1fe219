// Undo / redo of edits, as snapshots of the block structure.
//
// A History holds states[0..n] (states[0] is the initial structure) and the
// steps between them: step i turned states[i] into states[i+1] by its edits.
// The cursor is the index of the current state. apply() runs the edit on the
// current state (femesh::apply; on InputError the history is unchanged),
// drops the states after the cursor (no redo after a new edit) and pushes the
// result; undo() / redo() move the cursor.
//
// Gestures: an edit given with a non-empty gesture id equal to the last
// step's, while that step is the current one, is merged into it (a drag of a
// vertex sends many moves; they undo as one step).
//
// A snapshot copies the structure: O(B) memory per step for B blocks.
#pragma once

#include <string>
#include <vector>

#include "femesh/blocks/edits.hpp"

namespace femesh {

struct HistoryStep {
  std::vector<Edit> edits;  // in order; several when a gesture was merged
  std::string gesture;      // empty: not part of a gesture
  bool operator==(const HistoryStep&) const = default;
};

class History {
 public:
  History() : states_(1) {}
  explicit History(BlockStructure initial) : states_{std::move(initial)} {}
  // Restores a saved history; throws InputError("history", ...) unless
  // states.size() == steps.size() + 1 and cursor < states.size().
  History(std::vector<BlockStructure> states, std::vector<HistoryStep> steps, size_t cursor);

  const BlockStructure& current() const { return states_[cursor_]; }

  void apply(const Edit& edit, const std::string& gesture = {});
  bool can_undo() const { return cursor_ > 0; }
  bool can_redo() const { return cursor_ + 1 < states_.size(); }
  // Throw InputError("undo"/"redo", "nothing to undo") at either end.
  void undo();
  void redo();

  const std::vector<BlockStructure>& states() const { return states_; }
  const std::vector<HistoryStep>& steps() const { return steps_; }
  size_t cursor() const { return cursor_; }

  bool operator==(const History&) const = default;

 private:
  std::vector<BlockStructure> states_;
  std::vector<HistoryStep> steps_;
  size_t cursor_ = 0;
};

}  // namespace femesh

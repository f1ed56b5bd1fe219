// Keeping VTK quiet during a read or write: its errors and warnings are
// collected, never printed.
//
// VTK reports problems through vtkErrorMacro / vtkWarningMacro and, in some
// readers, vtkGenericWarningMacro with no object to observe; VTK 9.1 sends them
// to the process-wide vtkOutputWindow and to vtkLogger (loguru), both of which
// print on stderr, and carries on. femesh's library never prints, so each VTK
// read or write runs inside a VtkMessages: for its lifetime the output window
// is replaced by one that collects the messages and vtkLogger's stderr
// verbosity is off; both are restored at the end. Objects passed to watch()
// report theirs through observers (VTK then skips the window for them).
//
// Both settings are global: instances are serialised by a (recursive) mutex,
// so VTK file I/O in femesh runs one at a time and instances nest on one
// thread (the innermost collects); messages VTK emits from other threads
// meanwhile are collected too.
//
// Messages are kept without VTK's "ERROR: In <file>, line <n>" and
// "<class> (<address>): " prefixes, on one line. A warning that mentions an
// error counts as an error: VTK's legacy readers report failed reads ("Error
// reading binary data!", "Error reading ascii data") as warnings only.
//
// Use: construct, run the reader or writer, then
//   if (messages.has_errors()) throw InputError(path, messages.error_summary());
// Cost: O(1) per message (O(#errors) per message for error_summary()).
#pragma once

#include <memory>
#include <string>

class vtkObject;

namespace femesh {

class VtkMessages {
 public:
  VtkMessages();
  ~VtkMessages();
  VtkMessages(const VtkMessages&) = delete;
  VtkMessages& operator=(const VtkMessages&) = delete;

  // Collects the errors and warnings of `object` (a reader) through observers,
  // which are removed again at the end if the object still lives.
  void watch(vtkObject* object);

  // True if VTK reported an error, or a warning that mentions one.
  bool has_errors() const;
  // The first error VTK reported as one; if none, the first warning that
  // mentions an error; empty if neither. The pipeline's echo of a failed
  // algorithm ("<class> failed") comes only if there is nothing else.
  std::string first_error() const;
  // The errors in order on one line, separated by "; ", repeats and the
  // pipeline's echo (when there are others) left out; empty if none.
  std::string error_summary() const;
  // The first warning that does not count as an error; empty if none.
  std::string first_warning() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace femesh

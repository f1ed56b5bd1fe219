// Keeping VTK quiet: its messages are captured, never printed.
//
// VTK reports problems through vtkErrorMacro / vtkWarningMacro and, in some
// readers, vtkGenericWarningMacro with no object to observe; VTK 9.1 sends them
// to the process-wide vtkOutputWindow and to vtkLogger (loguru), both of which
// print on stderr. femesh's library never prints, so each VTK read or write
// runs inside a VtkMessageCapture: for its lifetime the output window is
// replaced by one that records the messages and vtkLogger's stderr verbosity is
// off; both are restored at the end. The caller turns the first error into an
// InputError.
//
// Both settings are global: captures are serialised by a mutex (VTK file I/O
// in femesh runs one at a time), and messages VTK emits from other threads
// meanwhile are captured too.
// Cost: O(1) per message.
#pragma once

#include <memory>
#include <string>

namespace femesh {

class VtkMessageCapture {
 public:
  VtkMessageCapture();
  ~VtkMessageCapture();
  VtkMessageCapture(const VtkMessageCapture&) = delete;
  VtkMessageCapture& operator=(const VtkMessageCapture&) = delete;

  bool has_error() const;
  // The first error, without VTK's "ERROR: In <file>, line <n>" and
  // "<class> (<address>): " prefixes; empty if none.
  std::string first_error() const;
  // The first warning, likewise. VTK's legacy reader reports malformed data
  // ("Error reading ascii data") as a warning only.
  std::string first_warning() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace femesh

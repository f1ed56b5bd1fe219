// Keeping VTK quiet while reading a surface: its errors and warnings are
// collected instead of printed.
//
// VTK reports problems by printing to its output window (stderr on Linux) and
// to vtkLogger, and carries on. The library never prints, so while a
// VtkMessageLog lives, every VTK message on this thread is collected, and
// objects passed to watch() report theirs through observers (which VTK prefers
// to the window). Each construction makes sure VTK's process-wide output
// window is femesh's silent one, which only forwards to the live log of the
// calling thread, and turns vtkLogger's stderr output off; they stay so
// afterwards. (io's VtkMessageCapture swaps the window only for its own
// lifetime and restores the previous one, so the two coexist when used one at
// a time.)
// Warnings that mention an error count as errors: VTK's legacy reader reports
// failed reads ("Error reading binary data!") as warnings.
// Use: construct, run the reader, then
//   if (messages.has_errors()) throw InputError(path, messages.error_summary());
// A watched object must not outlive the log. Cost O(1) per message.
#pragma once

#include <string>
#include <vector>

class vtkObject;

namespace femesh {

class VtkMessageLog {
 public:
  VtkMessageLog();
  ~VtkMessageLog();
  VtkMessageLog(const VtkMessageLog&) = delete;
  VtkMessageLog& operator=(const VtkMessageLog&) = delete;

  // Collects the errors and warnings of `object` (a reader) through observers.
  void watch(vtkObject* object);

  bool has_errors() const { return !errors_.empty(); }
  const std::vector<std::string>& errors() const { return errors_; }
  const std::vector<std::string>& warnings() const { return warnings_; }
  // The errors on one line, without VTK's source-file locations and pointers.
  std::string error_summary() const;

  // Called by the silent window and the observers.
  void add_error(const char* text);
  void add_warning(const char* text);

 private:
  std::vector<std::string> errors_;
  std::vector<std::string> warnings_;
  VtkMessageLog* previous_;  // logs nest
};

}  // namespace femesh

#include "femesh/surface/vtk_message_log.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <mutex>
#include <regex>

namespace femesh {
namespace {

thread_local VtkMessageLog* active_log = nullptr;

// VTK's output window replaced: messages go to this thread's log, if any.
class SilentOutputWindow : public vtkOutputWindow {
 public:
  static SilentOutputWindow* New();
  void DisplayText(const char* text) override { warning(text); }
  void DisplayErrorText(const char* text) override {
    if (active_log) active_log->add_error(text);
  }
  void DisplayWarningText(const char* text) override { warning(text); }
  void DisplayGenericWarningText(const char* text) override { warning(text); }
  void DisplayDebugText(const char*) override {}

 private:
  static void warning(const char* text) {
    if (active_log) active_log->add_warning(text);
  }

 public:
  vtkTypeMacro(SilentOutputWindow, vtkOutputWindow)  // no ';' (-Wpedantic)
};
vtkStandardNewMacro(SilentOutputWindow);

// Installs the silent window unless it is already VTK's window (another part
// of femesh may have swapped windows and restored VTK's default since).
void install_silent_output_window() {
  static std::mutex mutex;
  static vtkSmartPointer<SilentOutputWindow> window = vtkSmartPointer<SilentOutputWindow>::New();
  const std::lock_guard lock(mutex);
  if (vtkOutputWindow::GetInstance() == window.Get()) return;
  vtkOutputWindow::SetInstance(window);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

void on_vtk_event(vtkObject*, unsigned long event, void* client_data, void* call_data) {
  auto* log = static_cast<VtkMessageLog*>(client_data);
  const char* text = static_cast<const char*>(call_data);
  if (event == vtkCommand::ErrorEvent) {
    log->add_error(text);
  } else {
    log->add_warning(text);
  }
}

// "ERROR: In /path/vtkX.cxx, line 12\nvtkX (0x55d0): Bad thing\n\n" -> "Bad thing".
std::string tidy(const char* text) {
  static const std::regex location(R"((ERROR|Warning|Generic Warning): In [^\n]*, line \d+\s*)");
  static const std::regex object(R"(\b\w+ \(0x[0-9a-fA-F]+\): )");
  static const std::regex spaces(R"(\s+)");
  std::string s = text ? text : "";
  s = std::regex_replace(s, location, "");
  s = std::regex_replace(s, object, "");
  s = std::regex_replace(s, spaces, " ");
  while (!s.empty() && s.back() == ' ') s.pop_back();
  while (!s.empty() && s.front() == ' ') s.erase(s.begin());
  return s;
}

}  // namespace

VtkMessageLog::VtkMessageLog() : previous_(active_log) {
  install_silent_output_window();
  active_log = this;
}

VtkMessageLog::~VtkMessageLog() { active_log = previous_; }

void VtkMessageLog::watch(vtkObject* object) {
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(on_vtk_event);
  callback->SetClientData(this);
  object->AddObserver(vtkCommand::ErrorEvent, callback);
  object->AddObserver(vtkCommand::WarningEvent, callback);
}

void VtkMessageLog::add_error(const char* text) {
  std::string s = tidy(text);
  if (s.empty()) return;
  // The pipeline's echo of a reader's failure: a dump of its request.
  static const std::regex pipeline_echo(R"(^Algorithm \w+\(0x[0-9a-fA-F]+\) returned failure)");
  if (std::regex_search(s, pipeline_echo)) s = "the reader failed";
  errors_.push_back(std::move(s));
}

void VtkMessageLog::add_warning(const char* text) {
  std::string s = tidy(text);
  if (s.empty()) return;
  // VTK's legacy reader reports read failures ("Error reading binary data!") as warnings.
  if (s.find("rror") != std::string::npos) {
    errors_.push_back(std::move(s));
  } else {
    warnings_.push_back(std::move(s));
  }
}

std::string VtkMessageLog::error_summary() const {
  std::string s;
  for (const auto& e : errors_) {
    if (s.find(e) != std::string::npos) continue;                  // VTK repeats itself
    if (e == "the reader failed" && errors_.size() > 1) continue;  // said better by the others
    if (!s.empty()) s += "; ";
    s += e;
  }
  return s;
}

}  // namespace femesh

// A vtkOutputWindow that records instead of printing; see vtk_message_capture.hpp.
#include "femesh/io/vtk_message_capture.hpp"

#include <vtkLogger.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>

#include <mutex>

namespace femesh {
namespace {

class RecordingOutputWindow : public vtkOutputWindow {
 public:
  static RecordingOutputWindow* New();
  vtkTypeMacro(RecordingOutputWindow, vtkOutputWindow)

      void DisplayText(const char*) override {}
  void DisplayErrorText(const char* text) override {
    if (!has_error) first_error = text != nullptr ? text : "";
    has_error = true;
  }
  void DisplayWarningText(const char* text) override { record_warning(text); }
  void DisplayGenericWarningText(const char* text) override { record_warning(text); }
  void DisplayDebugText(const char*) override {}

  void record_warning(const char* text) {
    if (first_warning.empty() && text != nullptr) first_warning = text;
  }

  bool has_error = false;
  std::string first_error;
  std::string first_warning;
};
vtkStandardNewMacro(RecordingOutputWindow)

    std::recursive_mutex& capture_mutex() {
  static std::recursive_mutex m;
  return m;
}

// "ERROR: In <file>, line <n>\n<class> (<address>): <text>\n\n" -> "<text>",
// likewise for "Warning:" and "Generic Warning:".
std::string strip_prefixes(std::string s) {
  const bool located = s.rfind("ERROR:", 0) == 0 || s.rfind("Warning:", 0) == 0 ||
                       s.rfind("Generic Warning:", 0) == 0;
  if (const size_t eol = s.find('\n'); located && eol != std::string::npos) s.erase(0, eol + 1);
  if (const size_t colon = s.find("): "); colon != std::string::npos) s.erase(0, colon + 3);
  while (!s.empty() && (s.back() == '\n' || s.back() == ' ')) s.pop_back();
  return s;
}

}  // namespace

struct VtkMessageCapture::State {
  std::unique_lock<std::recursive_mutex> lock{capture_mutex()};
  vtkSmartPointer<vtkOutputWindow> previous_window = vtkOutputWindow::GetInstance();
  // Without log callbacks (femesh adds none) the cutoff is the stderr verbosity.
  vtkLogger::Verbosity previous_verbosity = vtkLogger::GetCurrentVerbosityCutoff();
  vtkSmartPointer<RecordingOutputWindow> recorder = vtkSmartPointer<RecordingOutputWindow>::New();
};

VtkMessageCapture::VtkMessageCapture() : state_(std::make_unique<State>()) {
  vtkOutputWindow::SetInstance(state_->recorder);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

VtkMessageCapture::~VtkMessageCapture() {
  vtkLogger::SetStderrVerbosity(state_->previous_verbosity);
  vtkOutputWindow::SetInstance(state_->previous_window);
}

bool VtkMessageCapture::has_error() const { return state_->recorder->has_error; }

std::string VtkMessageCapture::first_error() const {
  return strip_prefixes(state_->recorder->first_error);
}

std::string VtkMessageCapture::first_warning() const {
  return strip_prefixes(state_->recorder->first_warning);
}

}  // namespace femesh

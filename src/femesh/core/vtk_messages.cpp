// A vtkOutputWindow that collects instead of printing; see vtk_messages.hpp.
#include "femesh/core/vtk_messages.hpp"

#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkLogger.h>
#include <vtkNew.h>
#include <vtkObjectFactory.h>
#include <vtkOutputWindow.h>
#include <vtkSmartPointer.h>
#include <vtkWeakPointer.h>

#include <mutex>
#include <regex>
#include <utility>
#include <vector>

namespace femesh {
namespace {

// "ERROR: In /path/vtkX.cxx, line 12\nvtkX (0x55d0): Bad thing\n\n" -> "Bad thing",
// likewise for "Warning:" and "Generic Warning:"; white space runs become one space.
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

struct Error {
  std::string text;
  bool reported_as_error;  // else a warning that mentions an error
  bool pipeline_echo;      // the executive's "returned failure" after the algorithm's own
};

// What one VtkMessages has collected, in order.
struct MessageList {
  std::vector<Error> errors;
  std::vector<std::string> warnings;

  void add_error(const char* text) {
    std::string s = tidy(text);
    if (s.empty()) return;
    // The pipeline's echo of an algorithm's failure: a dump of its request.
    static const std::regex echo(R"(^Algorithm (\w+)\(0x[0-9a-fA-F]+\) returned failure)");
    std::smatch match;
    const bool pipeline_echo = std::regex_search(s, match, echo);
    if (pipeline_echo) s = match[1].str() + " failed";
    errors.push_back({std::move(s), true, pipeline_echo});
  }

  void add_warning(const char* text) {
    std::string s = tidy(text);
    if (s.empty()) return;
    if (s.find("rror") != std::string::npos) {
      errors.push_back({std::move(s), false, false});
    } else {
      warnings.push_back(std::move(s));
    }
  }
};

// VTK's output window while a VtkMessages lives: messages go to its list.
class CollectingOutputWindow : public vtkOutputWindow {
 public:
  static CollectingOutputWindow* New();
  void DisplayText(const char* text) override { messages.add_warning(text); }
  void DisplayErrorText(const char* text) override { messages.add_error(text); }
  void DisplayWarningText(const char* text) override { messages.add_warning(text); }
  void DisplayGenericWarningText(const char* text) override { messages.add_warning(text); }
  void DisplayDebugText(const char*) override {}

  MessageList messages;

  vtkTypeMacro(CollectingOutputWindow, vtkOutputWindow)  // last, without ';': -Wpedantic
};
vtkStandardNewMacro(CollectingOutputWindow);

void on_vtk_event(vtkObject*, unsigned long event, void* client_data, void* call_data) {
  auto* messages = static_cast<MessageList*>(client_data);
  const char* text = static_cast<const char*>(call_data);
  if (event == vtkCommand::ErrorEvent) {
    messages->add_error(text);
  } else {
    messages->add_warning(text);
  }
}

std::recursive_mutex& vtk_messages_mutex() {
  static std::recursive_mutex m;
  return m;
}

struct Observer {
  vtkWeakPointer<vtkObject> object;
  unsigned long error_tag;
  unsigned long warning_tag;
};

}  // namespace

struct VtkMessages::State {
  std::unique_lock<std::recursive_mutex> lock{vtk_messages_mutex()};
  vtkSmartPointer<vtkOutputWindow> previous_window = vtkOutputWindow::GetInstance();
  // Without log callbacks (femesh adds none) the cutoff is the stderr verbosity.
  vtkLogger::Verbosity previous_verbosity = vtkLogger::GetCurrentVerbosityCutoff();
  vtkSmartPointer<CollectingOutputWindow> window = vtkSmartPointer<CollectingOutputWindow>::New();
  std::vector<Observer> observers;
};

VtkMessages::VtkMessages() : state_(std::make_unique<State>()) {
  vtkOutputWindow::SetInstance(state_->window);
  vtkLogger::SetStderrVerbosity(vtkLogger::VERBOSITY_OFF);
}

VtkMessages::~VtkMessages() {
  for (const Observer& o : state_->observers) {
    if (o.object) {
      o.object->RemoveObserver(o.error_tag);
      o.object->RemoveObserver(o.warning_tag);
    }
  }
  vtkLogger::SetStderrVerbosity(state_->previous_verbosity);
  vtkOutputWindow::SetInstance(state_->previous_window);
}

void VtkMessages::watch(vtkObject* object) {
  vtkNew<vtkCallbackCommand> callback;
  callback->SetCallback(on_vtk_event);
  callback->SetClientData(&state_->window->messages);
  state_->observers.push_back({object, object->AddObserver(vtkCommand::ErrorEvent, callback),
                               object->AddObserver(vtkCommand::WarningEvent, callback)});
}

bool VtkMessages::has_errors() const { return !state_->window->messages.errors.empty(); }

std::string VtkMessages::first_error() const {
  const Error* first = nullptr;
  auto rank = [](const Error& e) { return e.pipeline_echo ? 2 : e.reported_as_error ? 0 : 1; };
  for (const Error& e : state_->window->messages.errors) {
    if (first == nullptr || rank(e) < rank(*first)) first = &e;
  }
  return first ? first->text : "";
}

std::string VtkMessages::error_summary() const {
  const std::vector<Error>& errors = state_->window->messages.errors;
  std::string s;
  for (const Error& e : errors) {
    if (s.find(e.text) != std::string::npos) continue;   // VTK repeats itself
    if (e.pipeline_echo && errors.size() > 1) continue;  // said better by the others
    if (!s.empty()) s += "; ";
    s += e.text;
  }
  return s;
}

std::string VtkMessages::first_warning() const {
  const std::vector<std::string>& warnings = state_->window->messages.warnings;
  return warnings.empty() ? "" : warnings.front();
}

}  // namespace femesh

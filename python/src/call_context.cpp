// See call_context.hpp.
#include "call_context.hpp"

#include "femesh/core/error.hpp"

namespace femesh::python {

CallContext::CallContext(py::object progress, py::object threads) : progress_(std::move(progress)) {
  if (!progress_.is_none() && !PyCallable_Check(progress_.ptr())) {
    throw InputError("progress", "must be a callable taking one message (str), or None");
  }
  if (!threads.is_none()) {
    if (!py::isinstance<py::int_>(threads) || threads.cast<long long>() < 1 ||
        threads.cast<long long>() > 4096) {
      throw InputError("threads", "must be an integer in 1..4096, or None for every core");
    }
    threads_ = threads.cast<int>();
  }
  if (!progress_.is_none()) {
    log_ = PhaseLog([this](const std::string& message) { report(message); });
  }
}

void CallContext::report(const std::string& message) {
  py::gil_scoped_acquire acquire;
  if (error_) return;
  try {
    progress_(message);
  } catch (py::error_already_set& e) {
    error_.emplace(std::move(e));
  }
}

void CallContext::raise_callback_error() {
  if (!error_) return;
  py::error_already_set e = std::move(*error_);
  error_.reset();
  throw e;
}

}  // namespace femesh::python

// How a long call of the library runs from Python: without the GIL, on at most
// `threads` threads, reporting its phases to an optional callback.
//
// The library reports progress through a PhaseLog (core/phase_log.hpp): one
// message as each phase starts and ends, on the calling thread. CallContext
// gives such a log whose sink takes the GIL back for the callback. If the
// callback raises, it is called no more, the library runs to its end (a phase
// cannot be abandoned halfway) and the exception is raised when the call
// returns. threads > 0 runs the call in a oneTBB arena of that many threads
// (every parallel loop inside uses it); 0 uses the whole machine.
#pragma once

#include <pybind11/pybind11.h>
#include <tbb/task_arena.h>

#include <optional>
#include <string>

#include "femesh/core/phase_log.hpp"

namespace femesh::python {

namespace py = pybind11;

class CallContext {
 public:
  // progress: None or a callable taking one str. threads: None or an int >= 1.
  CallContext(py::object progress, py::object threads);
  CallContext(const CallContext&) = delete;
  CallContext& operator=(const CallContext&) = delete;

  PhaseLog& log() { return log_; }

  // Runs f() with the GIL released, in the arena if any; then raises what the
  // callback raised. f must not touch Python objects.
  template <class F>
  auto run(F&& f) {
    std::optional<decltype(f())> result;
    {
      py::gil_scoped_release release;
      if (threads_ > 0) {
        tbb::task_arena arena(threads_);
        arena.execute([&] { result.emplace(f()); });
      } else {
        result.emplace(f());
      }
    }
    raise_callback_error();
    return std::move(*result);
  }

 private:
  void report(const std::string& message);  // the sink: called without the GIL
  void raise_callback_error();

  py::object progress_;
  int threads_ = 0;
  std::optional<py::error_already_set> error_;
  PhaseLog log_;
};

}  // namespace femesh::python

// Timing and progress of the pipeline's phases.
//
// A PhaseLog records the wall time of each named phase (for the --json summary
// and the benchmarks) and, when it has a progress sink, reports the start and
// end of each phase (the CLI prints them on stderr when it is a terminal).
#pragma once

#include <chrono>
#include <functional>
#include <string>
#include <vector>

namespace femesh {

struct PhaseTime {
  std::string name;
  double seconds = 0.0;
};

class PhaseLog {
 public:
  using Sink = std::function<void(const std::string& message)>;

  PhaseLog() = default;
  explicit PhaseLog(Sink sink) : sink_(std::move(sink)) {}

  // Runs f as the phase `name`, timing it; returns what f returns.
  template <class F>
  decltype(auto) run(const std::string& name, F&& f) {
    Scope scope(*this, name);
    return f();
  }

  void note(const std::string& message) const {
    if (sink_) sink_(message);
  }

  const std::vector<PhaseTime>& phases() const { return phases_; }
  double total_seconds() const {
    double s = 0;
    for (const auto& p : phases_) s += p.seconds;
    return s;
  }

 private:
  struct Scope {
    Scope(PhaseLog& log, std::string name)
        : log(log), name(std::move(name)), start(std::chrono::steady_clock::now()) {
      log.note(this->name + " ...");
    }
    ~Scope() {
      const double s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      log.phases_.push_back({name, s});
      log.note(name + " done (" + std::to_string(s).substr(0, 6) + " s)");
    }
    PhaseLog& log;
    std::string name;
    std::chrono::steady_clock::time_point start;
  };

  Sink sink_;
  std::vector<PhaseTime> phases_;
};

}  // namespace femesh

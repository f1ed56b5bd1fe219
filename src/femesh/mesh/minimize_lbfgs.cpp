#include "femesh/mesh/minimize_lbfgs.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace femesh {
namespace {

// Chunks of a fixed size, whatever the number of threads: the partition (and so
// the rounding of every sum) is a function of the length alone.
constexpr size_t kChunk = 8192;

template <class F>
void for_chunks(size_t n, F&& f) {
  const size_t num_chunks = (n + kChunk - 1) / kChunk;
  if (num_chunks <= 1) {
    if (n > 0) f(size_t{0}, size_t{0}, n);
    return;
  }
  tbb::parallel_for(tbb::blocked_range<size_t>(0, num_chunks, 1),
                    [&](const tbb::blocked_range<size_t>& r) {
                      for (size_t c = r.begin(); c != r.end(); ++c)
                        f(c, c * kChunk, std::min(n, (c + 1) * kChunk));
                    });
}

// y += a x
void axpy(double a, std::span<const double> x, std::span<double> y) {
  for_chunks(x.size(), [&](size_t, size_t lo, size_t hi) {
    for (size_t i = lo; i < hi; ++i) y[i] += a * x[i];
  });
}

}  // namespace

double deterministic_dot(std::span<const double> a, std::span<const double> b) {
  const size_t n = a.size();
  const size_t num_chunks = (n + kChunk - 1) / kChunk;
  // Partial sums on the stack up to 64 chunks (5 * 10^5 values), the usual case.
  std::array<double, 64> small{};
  std::vector<double> large(num_chunks > small.size() ? num_chunks : 0);
  double* partial = num_chunks > small.size() ? large.data() : small.data();
  for_chunks(n, [&](size_t c, size_t lo, size_t hi) {
    double s = 0;
    for (size_t i = lo; i < hi; ++i) s += a[i] * b[i];
    partial[c] = s;
  });
  double sum = 0;
  for (size_t c = 0; c < num_chunks; ++c) sum += partial[c];
  return sum;
}

LbfgsReport minimize_lbfgs(LbfgsProblem& problem, std::vector<double>& x,
                           const LbfgsOptions& options) {
  const size_t n = x.size();
  LbfgsReport report;
  std::vector<double> g(n), d(n), x_trial(n), g_trial(n);
  double energy = problem.evaluate(x, g);
  report.evaluations = 1;
  report.energy_before = report.energy_after = energy;
  if (n == 0 || !std::isfinite(energy)) return report;
  problem.accepted();

  const int m = std::max(1, options.memory);
  std::vector<std::vector<double>> s(m, std::vector<double>(n)), y(m, std::vector<double>(n));
  std::vector<double> rho(m), alpha(m);
  int stored = 0, newest = -1, stalled = 0;
  bool reset_once = false;

  for (int it = 0; it < options.max_iterations; ++it) {
    // Two-loop recursion: d = -H g.
    for (size_t i = 0; i < n; ++i) d[i] = -g[i];
    for (int k = 0; k < stored; ++k) {
      const int at = (newest - k + m) % m;
      alpha[at] = rho[at] * deterministic_dot(s[at], d);
      axpy(-alpha[at], y[at], d);
    }
    if (stored > 0) {
      const double yy = deterministic_dot(y[newest], y[newest]);
      const double gamma = 1.0 / (rho[newest] * yy);  // s.y / y.y
      for (double& v : d) v *= gamma;
    }
    for (int k = stored - 1; k >= 0; --k) {
      const int at = (newest - k + m) % m;
      const double beta = rho[at] * deterministic_dot(y[at], d);
      axpy(alpha[at] - beta, s[at], d);
    }
    problem.limit(d);
    double slope = deterministic_dot(g, d);
    if (!(slope < 0)) {  // not a descent direction once limited: steepest descent
      for (size_t i = 0; i < n; ++i) d[i] = -g[i];
      problem.limit(d);
      slope = deterministic_dot(g, d);
      stored = 0;
      if (!(slope < 0)) break;  // zero gradient
    }

    // Backtracking from the full (limited) step; without curvature yet, d is
    // the gradient limited node by node, which overshoots: start lower.
    double t = stored > 0 ? 1.0 : options.first_step;
    double trial_energy = std::numeric_limits<double>::infinity();
    bool accepted = false;
    int shrinks = 0;
    for (int b = 0; b < options.max_backtracks && t > 0; ++b) {
      problem.step(x, d, t, x_trial);
      trial_energy = problem.evaluate(x_trial, g_trial);
      ++report.evaluations;
      if (trial_energy <= energy + options.armijo * t * slope) {
        accepted = true;
        break;
      }
      if (!std::isfinite(trial_energy) && shrinks < options.max_shrinks &&
          problem.shrink_blocked(d)) {
        ++shrinks;
        slope = deterministic_dot(g, d);
        if (!(slope < 0)) break;
        continue;  // the same t with the blocked nodes held back
      }
      shrinks = 0;
      t *= 0.5;
    }
    if (!accepted) {
      if (stored == 0 || reset_once) break;
      stored = 0;  // the memory misled the search: forget it once
      reset_once = true;
      continue;
    }
    // Curvature pair from the actual (projected) step.
    const int slot = (newest + 1) % m;
    for (size_t i = 0; i < n; ++i) {
      s[slot][i] = x_trial[i] - x[i];
      y[slot][i] = g_trial[i] - g[i];
    }
    const double sy = deterministic_dot(s[slot], y[slot]);
    if (sy > 1e-300) {
      rho[slot] = 1.0 / sy;
      newest = slot;
      stored = std::min(stored + 1, m);
    } else if (stored == m) {
      stored = m - 1;  // the slot held the oldest pair, now overwritten
    }
    reset_once = false;
    const double decrease = energy - trial_energy;
    problem.accepted();
    x.swap(x_trial);
    g.swap(g_trial);
    energy = trial_energy;
    ++report.iterations;
    // Converged when steps stop paying, three in a row: one tiny decrease
    // is often a badly scaled direction cut back hard by the line search.
    stalled = decrease <= options.relative_tolerance * std::abs(energy) ? stalled + 1 : 0;
    if (problem.done() || stalled >= 3) break;
  }
  report.energy_after = energy;
  return report;
}

}  // namespace femesh

// Limited-memory BFGS on a constrained set, for mesh optimization.
//
// Minimises an energy over x (#X doubles) that the problem keeps feasible:
// every trial point is problem.step(x, d, t), e.g. x + t d with surface nodes
// projected back onto their surface, and the problem's gradient is restricted
// to the feasible directions there (tangent planes), so the two-loop
// recursion's directions stay feasible too. An energy of +infinity is a wall:
// the backtracking line search never accepts it, so a barrier energy keeps the
// iterates inside its domain (valid hexes). Directions are shrunk by
// problem.limit (a trust radius per node), and a direction that is then no
// longer one of descent is replaced by the limited steepest descent.
// Line search: Armijo backtracking (halving) from t = 1 (first_step without
// curvature pairs); a trial behind the wall first shrinks only the blocked
// parts of d (problem.shrink_blocked), up to max_shrinks times per t.
// A curvature pair with s.y <= 0 is not stored. A failed line search resets
// the memory once (a steepest-descent step) before giving up.
// Deterministic: dot products sum fixed chunks in order, so the result does
// not depend on the number of threads. Memory: 2 m + 4 vectors of #X.
#pragma once

#include <span>
#include <vector>

namespace femesh {

class LbfgsProblem {
 public:
  virtual ~LbfgsProblem() = default;
  // The energy at feasible x (+infinity to reject it) and, in `gradient`, its
  // gradient restricted to the feasible directions at x.
  virtual double evaluate(std::span<const double> x, std::span<double> gradient) = 0;
  // The feasible point reached from x along d with step t, into x_out.
  virtual void step(std::span<const double> x, std::span<const double> d, double t,
                    std::span<double> x_out) = 0;
  // Shrinks d into the trust region around the current point (the last
  // accepted one), e.g. each node's displacement to its own radius, so that
  // the full step t = 1 is a reasonable first trial.
  virtual void limit(std::span<double> d) = 0;
  // Called when the point last evaluated becomes the current one.
  virtual void accepted() {}
  // Called when the point last evaluated, reached along d, was rejected as
  // +infinity: shrinks the parts of d that crossed the wall (e.g. the nodes of
  // the hexes that turned invalid) and returns true, so that the same step
  // length is tried again without holding back the rest; false to halve it.
  virtual bool shrink_blocked(std::span<double> /*d*/) { return false; }
  // True to stop after the step just accepted (its goal is reached).
  virtual bool done() const { return false; }
};

struct LbfgsOptions {
  int max_iterations = 100;
  int memory = 8;  // curvature pairs kept
  // Stop when three iterations in a row lower the energy by less than this
  // times |E| each.
  double relative_tolerance = 1e-7;
  double armijo = 1e-4;  // sufficient decrease
  int max_backtracks = 30;
  // Trials behind the wall that shrink the blocked parts of d before t is
  // halved (shrinking one node can block its neighbours in turn).
  int max_shrinks = 3;
  // The first trial step of an iteration without curvature pairs.
  double first_step = 0.25;
};

struct LbfgsReport {
  int iterations = 0;   // accepted steps
  int evaluations = 0;  // energy and gradient evaluations, line-search trials included
  double energy_before = 0;
  double energy_after = 0;
};

// x: a feasible start, overwritten with the result (never worse than the start).
LbfgsReport minimize_lbfgs(LbfgsProblem& problem, std::vector<double>& x,
                           const LbfgsOptions& options = {});

// sum a[i] b[i], in fixed chunks summed in order (bit-identical at any thread count).
double deterministic_dot(std::span<const double> a, std::span<const double> b);

}  // namespace femesh

// Lower bounds on the lengths of chosen edges, kept while nodes move: the
// boundary layer's thickness as part of its definition (issue 18), not only
// restored afterwards (layer_thickness.hpp).
//
// EdgeLengthBounds names node pairs and a minimum length for each (the
// boundary layer: each copy and its surface node, min_fraction x its target
// thickness). A stage that moves nodes builds an EdgeLengthGuard from the
// positions at its start: each edge's effective minimum is the smaller of its
// bound and its length then (so a start that already breaks a bound is never
// refused; the edge may only lengthen). A move of node n is admitted if every
// bounded edge at n stays at least its effective minimum.
//   - guarded smoothing and the searches (guarded_smoothing.hpp) refuse a
//     trial the guard does not admit;
//   - the optimizer's line search (optimize_hexes.hpp) treats a trial that
//     breaks a bound as a wall (+infinity), like a hex turned invalid, and
//     shrinks the steps of the nodes that broke it (EdgeBoundedProblem).
// Submeshes (hex_submesh.hpp) see the bounds renumbered (bounds_in_submesh).
// Cost: O(#bounds + #N) to build a guard; a check costs the bounded edges at
// the node. Nothing is allocated per check.
#pragma once

#include <array>
#include <span>
#include <vector>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/mesh/minimize_lbfgs.hpp"

namespace femesh {

struct EdgeLengthBounds {
  std::vector<std::array<Index, 2>> edges;  // node pairs
  std::vector<double> min_length;           // per edge (same units as the nodes)
  bool empty() const { return edges.empty(); }
};

// The bounds of the edges with both nodes in a submesh, in its numbering.
// node_of: per local node, its index in the whole mesh (ascending, as
// extract_hex_submesh makes it); num_nodes: the whole mesh's node count.
EdgeLengthBounds bounds_in_submesh(const EdgeLengthBounds& bounds,
                                   const std::vector<Index>& node_of, Index num_nodes);

class EdgeLengthGuard {
 public:
  // nodes: the positions at the stage's start (#N). Throws InputError if an
  // edge names a node out of range or the two arrays differ in size.
  EdgeLengthGuard(const EdgeLengthBounds& bounds, const std::vector<Vec3>& nodes);

  bool empty() const { return other_.empty(); }
  // Whether node n at its position in `nodes` keeps every bounded edge at it
  // at least its effective minimum.
  bool admits(const std::vector<Vec3>& nodes, Index n) const;
  // The same with node n at p instead.
  bool admits_at(const std::vector<Vec3>& nodes, Index n, const Vec3& p) const;

  // Per node: its bounded edges' other ends and effective minima.
  std::span<const Index> others(Index n) const {
    return {other_.data() + offsets_[n], other_.data() + offsets_[n + 1]};
  }
  std::span<const double> minima(Index n) const {
    return {minimum_.data() + offsets_[n], minimum_.data() + offsets_[n + 1]};
  }

 private:
  std::vector<Index> offsets_, other_;
  std::vector<double> minimum_;
};

// A line-search problem with the bounds as a wall: a trial point at which a
// variable's bounded edge is shorter than its effective minimum evaluates to
// +infinity (the inner problem is not evaluated), and shrink_blocked then
// quarters the steps of those variables only; everything else is the inner
// problem's. variables: the inner problem's nodes (ascending), 3 doubles
// each in x; nodes: the mesh's positions for the other nodes (read when an
// evaluation needs one). The guard must outlive the problem.
class EdgeBoundedProblem final : public LbfgsProblem {
 public:
  EdgeBoundedProblem(LbfgsProblem& inner, const EdgeLengthGuard& guard,
                     const std::vector<Index>& variables, const std::vector<Vec3>& nodes);

  double evaluate(std::span<const double> x, std::span<double> gradient) override;
  void step(std::span<const double> x, std::span<const double> d, double t,
            std::span<double> x_out) override {
    inner_.step(x, d, t, x_out);
  }
  void limit(std::span<double> d) override { inner_.limit(d); }
  void accepted() override { inner_.accepted(); }
  bool shrink_blocked(std::span<double> d) override;
  bool done() const override { return inner_.done(); }

 private:
  struct Bound {
    size_t variable;      // the bounded variable
    Index other;          // the edge's other node
    long other_variable;  // its variable index, or -1 (then read from nodes)
    double minimum;
  };
  LbfgsProblem& inner_;
  const std::vector<Vec3>& nodes_;
  std::vector<Bound> bounds_;         // every bounded edge at a variable
  std::vector<std::uint8_t> broken_;  // per variable: broke a bound at the last trial
  bool walled_ = false;               // the last trial was refused by a bound
};

}  // namespace femesh

// The barrier energy of the hexes around a set of movable nodes, as a problem
// for minimize_lbfgs.
//
// Variables: the positions of `variables` (#V node indices, ascending), 3 V
// doubles in node order. The energy is the sum of hex_barrier_energy over
// every hex with a variable corner (the "energy hexes"); all other nodes stay
// where they are. A variable with sliding[v] != 0 stays on the surface: every
// step moves it to the closest surface point of x + t d (exact, with its last
// triangle as hint), and its gradient is restricted to the plane of that
// triangle, so the quasi-Newton directions are tangential. Each node's step
// is limited to its trust radius: max_move times its mean incident edge
// (fixed at construction), and less near the wall: wall_margin times its
// worst incident hard hex's smallest coefficient (relative to its h_u h_v h_w) times
// that edge, so that a node of a nearly flat hex takes small steps without
// holding back all the others (a line search has one step length for all).
// Hexes are hard (by default) or soft: each kind has its energy parameters,
// hard ones with a wall (+infinity when a Bernstein coefficient is <= 0), so
// a line search keeps them valid; soft ones are those to be untangled.
// An evaluation redoes only the hexes with a corner that moved since the
// last one (shrinking a few blocked nodes in a line search moves only those).
// Deterministic: hexes are evaluated in fixed chunks whose sums are added in
// order, and each node's gradient sums its hexes in increasing order, so
// results are bit-identical at any thread count. Memory O(#energy hexes):
// 8 gradients each, allocated once; evaluations allocate nothing.
#pragma once

#include <limits>
#include <span>
#include <vector>

#include "femesh/mesh/hex_barrier_energy.hpp"
#include "femesh/mesh/minimize_lbfgs.hpp"
#include "femesh/mesh/node_hex_incidence.hpp"
#include "femesh/mesh/surface_constraint.hpp"

namespace femesh {

class HexRegionEnergy final : public LbfgsProblem {
 public:
  // nodes: the mesh's positions, read for fixed corners and overwritten with
  // trial positions of the variables (store() the result at the end).
  // inverse_sizes: 1 / the reference sizes (per local axis) of each hex of the mesh (#H).
  // surface may be null if no variable slides.
  HexRegionEnergy(std::vector<Vec3>& nodes, const std::vector<Hex>& hexes,
                  const NodeHexIncidence& incidence,
                  const std::vector<HexInverseSizes>& inverse_sizes, std::vector<Index> variables,
                  std::vector<std::uint8_t> sliding, const SurfaceConstraint* surface,
                  double max_move, double wall_margin);

  // The energy's parameters for the soft hexes and for the others (which
  // should have a wall, so that a hex valid at the start stays valid).
  void set_params(const HexBarrierParams& soft, const HexBarrierParams& hard) {
    soft_params_ = soft;
    hard_params_ = hard;
    stale_ = true;
  }
  // soft: #H flags of the mesh; by default no hex is soft.
  void set_soft(const std::vector<std::uint8_t>& soft);
  // Stop minimising as soon as every energy hex is valid (for untangling).
  void set_stop_when_valid(bool stop) { stop_when_valid_ = stop; }
  // Stop minimising once this many hex evaluations have been spent (only the
  // hexes an evaluation actually redoes count).
  void set_budget(double hex_evaluations) { budget_ = hex_evaluations; }
  double hex_evaluations() const { return spent_; }

  // The start: the variables' positions as they are (a sliding node is
  // projected onto the surface when it first moves; one that never moves is
  // left bit for bit), and the surface triangle of each sliding one.
  std::vector<double> start();
  // Writes x into the nodes.
  void store(std::span<const double> x);

  const std::vector<Index>& energy_hexes() const { return hexes_; }
  const std::vector<Index>& variables() const { return vars_; }
  Index num_variables() const { return static_cast<Index>(vars_.size()); }

  // Energy hexes with a Bernstein coefficient <= 0 at the last evaluation.
  Index num_invalid() const { return num_invalid_; }

  double evaluate(std::span<const double> x, std::span<double> gradient) override;
  void step(std::span<const double> x, std::span<const double> d, double t,
            std::span<double> x_out) override;
  void limit(std::span<double> d) override;
  void accepted() override { current_min_b_ = trial_min_b_; }
  // Quarters the step of every node of a hard hex that the last trial made invalid.
  bool shrink_blocked(std::span<double> d) override;
  bool done() const override {
    return (stop_when_valid_ && num_invalid_ == 0) || spent_ >= budget_;
  }

 private:
  std::vector<Vec3>& nodes_;
  const std::vector<Hex>& mesh_hexes_;
  const std::vector<HexInverseSizes>& inverse_sizes_;
  const SurfaceConstraint* surface_;
  std::vector<Index> vars_;
  std::vector<std::uint8_t> sliding_;
  std::vector<Index> hexes_;                         // energy hexes, ascending
  std::vector<Index> slot_offsets_, slots_;          // per variable: 8 local hex + corner
  std::vector<double> size_;                         // per variable: mean incident edge
  std::vector<Index> triangle_;                      // per variable: last surface triangle (-1)
  std::vector<Vec3> normal_;                         // per variable: its plane's normal (or 0)
  std::vector<HexGradient> hex_gradient_;            // per energy hex
  std::vector<std::uint8_t> soft_;                   // per energy hex
  std::vector<double> trial_min_b_, current_min_b_;  // per energy hex: last evaluated, accepted
  std::vector<std::uint8_t> shrunk_;                 // per variable: scratch of shrink_blocked
  std::vector<double> hex_energy_;                   // per energy hex, at the last evaluation
  std::vector<std::uint8_t> dirty_;                  // per energy hex: to evaluate again
  std::vector<std::uint8_t> moved_;  // per variable: moved since the last evaluation
  bool stale_ = true;                // every hex to evaluate again
  std::vector<double> chunk_energy_;
  std::vector<Index> chunk_invalid_;
  HexBarrierParams soft_params_{}, hard_params_{.wall = true};
  double max_move_, wall_margin_;
  bool stop_when_valid_ = false;
  double budget_ = std::numeric_limits<double>::infinity(), spent_ = 0;
  Index num_invalid_ = 0;
};

}  // namespace femesh

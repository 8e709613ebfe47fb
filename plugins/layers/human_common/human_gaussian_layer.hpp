// The layer behind `human_safety` and `human_visibility`: CoHAN's human_layers (mission_spec.md §5;
// [CP] `human_layers/src/human_layer.cpp`, `static_human_layer.cpp`, `human_visibility_layer.cpp`).
//
// What it is for: both layers draw the Gaussian of human_gaussian.hpp around the humans that stand
// still; `human_safety` draws all of it, `human_visibility` only the half behind the human
// (h · (p_cell − p_h) ≤ 0, h the human's heading). Each plugin is this class with its region and its
// default amplitude.
//
// Which humans (CoHAN HumanLayer::updateBounds): when some human of the world has an assessed state
// (HumanTrack::state != kUnknown, set by the host from the mode policy's previous decision), a human
// is drawn iff its state is kStatic (and, with `check_twist`, |vx| + |vy| + |ω| < `still_twist`). When no human is assessed
// (no mode policy; CoHAN: no states message for 1 s), every human is drawn if `draw_unassessed`.
// Humans with a non-finite position (or heading, for the visibility layer) are skipped.
//
// Writing (CoHAN updateCosts): cells whose centres lie in the (2·radius)² square around the human (or
// the body's, when larger),
// inside the update window and the grid; NO_INFORMATION (255) cells are skipped; a cell keeps
// max(cost, old), so costs are never lowered and never reach 255.
//
// Body (`body`, hanav, off by default): cells within the human's radius + the robot's footprint
// radius get at least 253 (inscribed, Nav2's meaning: the robot's centre here means its footprint
// touches the human), so no global path runs through a standing person and the band planner's
// feasibility check refuses a trajectory into one. Not 254: a lethal body would hide the humans
// behind it from the mode policy's line of sight, and count as a wall for the obstacle terms. A
// human whose disc already holds the robot's centre gets no body (the robot must be able to plan
// its way out); a human radius that is not a number >= 0 counts as 0, one above kMaxBodyRadius as
// that. Each human's square then has half-side max(radius, body radius).
//
// Bounds: the host clears the update window to free before the layers write it (Nav2
// LayeredCostmap::updateMap), so `update_bounds` asks for this cycle's squares and last cycle's
// (a human who moved or stopped being static has its old area cleared). Squares are clipped to the
// grid, so bounds stay finite. Hot methods do not allocate, throw or log.
#pragma once

#include <span>

#include "hanav/costmap.hpp"
#include "hanav/layer.hpp"
#include "hanav/params.hpp"
#include "hanav/types.hpp"
#include "layers/human_common/human_gaussian.hpp"

namespace hanav::plugins::layers {

enum class HumanGaussianRegion { kAround, kBehind };

struct HumanSelection {
  double still_twist = 1e-4;    // |vx| + |vy| + |ω| below this counts as standing still
  bool draw_unassessed = true;  // draw every human when none has an assessed state
  bool check_twist = false;     // also require the twist test (CoHAN); off: the kStatic mark decides
};

// True when some human has a state other than kUnknown.
[[nodiscard]] bool any_human_assessed(std::span<const HumanTrack> humans);
// The rule above (state and twist only; the pose is checked by the layer).
[[nodiscard]] bool draws_human(const HumanTrack& human, bool any_assessed, const HumanSelection& selection);

class HumanGaussianLayer : public Layer {
 public:
  // The parameters both layers share; only the default amplitude differs.
  static ParamSchema schema(double default_amplitude);
  // A human radius beyond this (m) is clamped for the body disc: the square stays bounded.
  static constexpr double kMaxBodyRadius = 5.0;

  Status configure(const Params& params, PluginHost& host) override;
  Status on_geometry(const GridGeometry& geometry) override;
  void update_bounds(const LayerContext& context, WorldBounds& bounds) override;
  void update_costs(const LayerContext& context, Costmap& master, const CellBounds& window) override;

  [[nodiscard]] const HumanGaussian& gaussian() const { return gaussian_; }
  [[nodiscard]] const HumanSelection& selection() const { return selection_; }

 protected:
  explicit HumanGaussianLayer(HumanGaussianRegion region) : region_(region) {}

 private:
  [[nodiscard]] bool pose_usable(const Pose2D& pose) const;
  // The body disc's radius for this human (m); negative without `body` or when the robot's centre
  // is inside it.
  [[nodiscard]] double body_radius(const HumanTrack& human, const Pose2D& robot) const;
  // Half-side of the square drawn for this human: the Gaussian's radius or the body's, the larger.
  [[nodiscard]] double reach(const HumanTrack& human, const Pose2D& robot) const;
  // The square of half-side r round the pose, clipped to the grid (world coordinates); false when
  // it misses the grid.
  [[nodiscard]] bool square_on_grid(const Pose2D& pose, double r, WorldBounds& square) const;
  // Writes one human into the master cells inside `clip` (already inside the window and grid).
  void draw(const HumanTrack& human, const Pose2D& robot, Costmap& master, const CellBounds& clip) const;

  HumanGaussianRegion region_;
  HumanGaussian gaussian_;
  HumanSelection selection_;
  GridGeometry geometry_;
  bool has_geometry_ = false;
  WorldBounds previous_;  // the union of the squares drawn last cycle
  double body_margin_ = -1.0;  // the robot's footprint radius with `body`, else negative
};

}  // namespace hanav::plugins::layers

// `ideal` human model: moves exactly as the robot's planner predicted it would.
//
// What it is for: the planner's ideal case (scenario.md): a human who behaves as predicted isolates
// planning quality from prediction errors. Each step it looks up the `HumanPrediction` with its id
// in `world.planner_predictions` and:
//
// - locates itself on the predicted path: the point nearest its current position (projection on
//   the nearest segment; ties go to the earlier segment) and that point's time s on the path,
//   interpolated between the two predicted poses;
// - moves to the path's point at time s + dt, i.e. at the speed of the predicted path there
//   (segment length / time between its poses), across as many segments as dt covers. It is placed
//   on the path, so a lateral offset from it (e.g. perception noise in the prediction's start) is
//   removed in one step. Past the prediction's last pose it stands at that pose, waiting for the
//   next prediction. Only the prefix of the path with finite values and increasing times is used; a
//   path with one usable pose (or none) means "stays here".
// - with no prediction for it (none with its id, or an empty path) it walks straight to
//   `agent.goal` at `agent.speed` (exact arrival), or stands when it has no goal.
//
// Heading = direction of the segment it ends on (kept while standing); velocity = that segment's
// velocity (zero when standing); omega = heading change / dt. `finished()` becomes true once it is
// within `goal_tolerance` of its goal (never without a goal); from then on it stands still.
// `step` does not allocate, throw or log.
#pragma once

#include <cstdint>
#include <optional>

#include "hanav/human_model.hpp"
#include "hanav/params.hpp"

namespace hanav::plugins {

class IdealHuman final : public HumanModel {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status reset(const HumanAgent& agent, std::uint64_t seed) override;
  bool step(const HumanWorldView& world, double dt, HumanTrack& self) override;
  [[nodiscard]] bool finished() const override { return finished_; }

 private:
  // Moves along `path` (at least two poses with increasing times) for dt; sets velocity.
  void follow(const TimedPath& path, std::size_t usable, double dt, Twist2D& velocity);
  void walk_to_goal(double dt, Twist2D& velocity);
  void check_goal();

  double goal_tolerance_ = 0.2;
  bool configured_ = false;

  int id_ = 0;
  std::optional<Point2D> goal_;
  double speed_ = 0.0;
  Point2D position_;
  double heading_ = 0.0;
  bool finished_ = false;
  bool reset_done_ = false;
};

}  // namespace hanav::plugins

// `scripted` human model: walks a fixed route at constant speed and ignores everyone.
//
// What it is for: reproducible test situations (a person on a joystick who does not react): the
// human walks straight segments from its start through `agent.waypoints` in order at
// `agent.speed`, then (when the agent also has a `goal` that is not the last waypoint) on to the
// goal's position. With no waypoints it walks straight to the goal; with neither, `reset` fails.
//
// Exact arrival: a step covers speed * (moving time) of route length; when that passes a waypoint
// the rest is spent on the next segment within the same step, so the human never overshoots and
// never loses distance at corners. After the last point it stands there and `finished()` is true,
// unless `loop`: then it walks back to the first waypoint and round again, never finishing (a route
// whose closed cycle has no length cannot loop and finishes).
//
// Pauses: for each `agent.pauses` entry the human stands still during the absolute simulated
// time interval [at, at + duration); a step that overlaps a pause moves only for the part of `dt`
// outside it. Overlapping pauses are merged.
//
// State after a step (at world.time + dt): pose on the route, heading = direction of the segment
// it last walked (kept while standing), velocity = speed along the current segment, zero while
// paused (at the end time) or finished; omega = heading change over the step / dt.
// `step` does not allocate, throw or log.
#pragma once

#include <cstdint>
#include <vector>

#include "hanav/human_model.hpp"
#include "hanav/params.hpp"

namespace hanav::plugins {

class ScriptedHuman final : public HumanModel {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status reset(const HumanAgent& agent, std::uint64_t seed) override;
  bool step(const HumanWorldView& world, double dt, HumanTrack& self) override;
  [[nodiscard]] bool finished() const override { return finished_; }

 private:
  struct Interval {
    double begin = 0.0;
    double end = 0.0;
  };
  // Seconds of [t0, t1] covered by pauses.
  [[nodiscard]] double paused_time(double t0, double t1) const;
  [[nodiscard]] bool paused_at(double t) const;
  // Walks `length` metres along the route (exact arrival at waypoints).
  void advance(double length);
  // Called on reaching route_[next_]: selects the next target or finishes.
  void arrive();

  bool loop_configured_ = false;

  std::vector<Point2D> route_;    // targets in order (waypoints, then the goal if distinct)
  std::vector<Interval> pauses_;  // sorted, disjoint
  std::size_t next_ = 0;          // index of the target being walked to
  bool loop_ = false;             // loop_configured_ and the closed route has a length
  double cycle_length_ = 0.0;     // route_[0] -> ... -> route_.back() -> route_[0], m
  double speed_ = 0.0;
  Point2D position_;
  double heading_ = 0.0;
  bool finished_ = false;
  bool reset_done_ = false;
};

}  // namespace hanav::plugins

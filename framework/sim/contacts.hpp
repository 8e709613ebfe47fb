// Contact detection between the robot footprint (a disc) and humans (discs) or occupied map cells,
// checked on the motion swept between two simulation steps (metrics.md `collisions`): an event
// starts when an overlap begins and ends when it no longer holds.
#pragma once

#include <span>
#include <vector>

#include "framework/sim/episode_log.hpp"
#include "hanav/costmap.hpp"
#include "hanav/types.hpp"

namespace hanav::framework::sim {

// Smallest distance between two discs' centres over a step in which both move linearly:
// robot p0 -> p1 and the other q0 -> q1, at the same rate.
double min_distance_swept(Point2D p0, Point2D p1, Point2D q0, Point2D q1);

// True when a disc of `radius` centred anywhere on the segment a-b overlaps a lethal cell
// (a cell overlaps when its nearest point is closer than `radius` to the centre).
bool disc_hits_map(const Costmap& map, Point2D a, Point2D b, double radius);

class ContactTracker {
 public:
  explicit ContactTracker(double robot_radius) : robot_radius_(robot_radius) {}
  // One step: the robot moved a -> b; `before`/`after` the present humans (matched by id; a human
  // not in `before` is checked at its `after` position). New events are appended to `events`.
  void step(double t, const Costmap& map, Point2D a, Point2D b, std::span<const HumanTrack> before,
            std::span<const HumanTrack> after, std::vector<ContactEvent>& events);

 private:
  double robot_radius_;
  bool map_contact_ = false;
  std::vector<int> touching_;  // ids of humans in contact at the last step
};

}  // namespace hanav::framework::sim

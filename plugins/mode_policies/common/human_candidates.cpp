#include "mode_policies/common/human_candidates.hpp"

#include <algorithm>

namespace hanav::mode_policies {

Placement place_human(const Pose2D& robot, const HumanTrack& human, double planning_radius, double footprint_radius,
                      double& distance) {
  distance = 0.0;
  if (!usable(human)) return Placement::kInvalid;
  // rh = p_h − p_r; ahead = rh·(cos ψ_r, sin ψ_r); dist = ‖rh‖ (mission_spec.md §3.2 step 1).
  const double dx = human.pose.x - robot.x;
  const double dy = human.pose.y - robot.y;
  distance = planar_norm(dx, dy);
  if (distance < footprint_radius) return Placement::kInsideFootprint;
  const double ahead = dx * std::cos(robot.theta) + dy * std::sin(robot.theta);
  if (ahead < 0.0) return Placement::kBehind;
  // dist < 10 m (strict, as CoHAN's `planning_radius` test; §3.2 step 3).
  if (!(distance < planning_radius)) return Placement::kTooFar;
  return Placement::kCandidate;
}

void collect_candidates(const WorldSnapshot& world, double planning_radius, double footprint_radius,
                        std::vector<Placement>& placements, std::vector<Candidate>& candidates) {
  collect_candidates(world, world.robot.pose, planning_radius, footprint_radius, placements, candidates);
}

void collect_candidates(const WorldSnapshot& world, const Pose2D& viewpoint, double planning_radius,
                        double footprint_radius, std::vector<Placement>& placements, std::vector<Candidate>& candidates) {
  placements.clear();
  candidates.clear();
  for (std::size_t i = 0; i < world.humans.size(); ++i) {
    double d = 0.0;
    const Placement p = place_human(viewpoint, world.humans[i], planning_radius, footprint_radius, d);
    placements.push_back(p);
    if (p == Placement::kCandidate) candidates.push_back({i, d});
  }
  // Sorted by distance (§3.2 step 3); the index breaks ties so the order is deterministic.
  // std::sort, not std::stable_sort: the latter may allocate a buffer.
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    return a.distance < b.distance || (a.distance == b.distance && a.index < b.index);
  });
}

}  // namespace hanav::mode_policies

// The humans a mode policy considers: CoHAN's "planning radius" candidates (mission_spec.md §3.2
// step 3, [CP] ros.cpp::humansCB): within `planning_radius` of the robot and in front of it
// (ahead = (p_h − p_r)·(cos ψ_r, sin ψ_r) ≥ 0), sorted by distance.
//
//   std::vector<mode_policies::Placement> placements;   // reserved in configure
//   std::vector<mode_policies::Candidate> candidates;
//   mode_policies::collect_candidates(world, 10.0, host.robot().footprint_radius, placements, candidates);
//   for (const Candidate& c : candidates) world.humans[c.index] ...   // nearest first
//
// hanav adds two rules CoHAN does not have: a track with a non-finite pose or velocity is no
// candidate (kInvalid), and neither is a human whose centre lies inside the robot's footprint
// (kInsideFootprint): such a track is the robot seen by its own tracker or a collision that
// already happened, and a human band starting inside the robot cannot be optimised.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hanav/sdk/kinematics.hpp"
#include "hanav/types.hpp"
#include "hanav/world.hpp"

namespace hanav::mode_policies {

using sdk::finite;
// A track the policies can reason about: finite pose, velocity and radius.
inline bool usable(const HumanTrack& h) { return finite(h.pose) && finite(h.velocity) && std::isfinite(h.radius); }

// Where a tracked human lies for the policy.
enum class Placement : std::uint8_t {
  kInvalid,          // non-finite pose, velocity or radius: skipped
  kInsideFootprint,  // centre within the robot's footprint radius: ignored
  kBehind,           // ahead < 0
  kTooFar,           // distance ≥ planning_radius
  kCandidate,
};

struct Candidate {
  std::size_t index = 0;  // into world.humans
  double distance = 0.0;  // m, robot centre to human centre
};

// The placement of `human` seen from `robot`; `distance` receives the centre distance (0 when invalid).
Placement place_human(const Pose2D& robot, const HumanTrack& human, double planning_radius, double footprint_radius,
                      double& distance);

// placements[i] for every world.humans[i], and the candidates nearest first (ties in world order).
// Both vectors are replaced; they allocate only when they grow past their capacity.
void collect_candidates(const WorldSnapshot& world, double planning_radius, double footprint_radius,
                        std::vector<Placement>& placements, std::vector<Candidate>& candidates);
// The same seen from `viewpoint` instead of the robot's pose (e.g. the robot's position with the
// heading it had before it turned while backing off).
void collect_candidates(const WorldSnapshot& world, const Pose2D& viewpoint, double planning_radius,
                        double footprint_radius, std::vector<Placement>& placements, std::vector<Candidate>& candidates);

// The map pose of the offset (forward, left) in the robot frame, keeping the robot's heading
// (CoHAN's backoff candidates, mission_spec.md §3.4).
inline Pose2D robot_frame_to_map(const Pose2D& robot, double forward, double left) {
  const double c = std::cos(robot.theta);
  const double s = std::sin(robot.theta);
  return {robot.x + c * forward - s * left, robot.y + s * forward + c * left, robot.theta};
}

}  // namespace hanav::mode_policies

// The social-force walker shared by the simulated-human models (`social_force`, `conflict_aware`).
//
// What it is for: one semi-implicit Euler step of a pedestrian pushed by the forces below: the variant
// of Moussaïd, Helbing, Garnier, Johansson, Combe & Theraulaz 2009 ("Experimental study of the
// behavioural mechanisms underlying self-organization in human crowds", Proc. R. Soc. B 276,
// 2755-2762) used by pedsim, lightsfm, PySocialForce and HuNavSim (performance.md §4.1):
//
//   goal      f_goal = w_goal · (v_des − v) / τ                         (the paper's Eq. 1, weighted)
//   social    per other agent j, with e = unit(x_j − x), D = λ (v − v_j) + e, t = D/‖D‖,
//             n = t rotated +90°, θ = signed angle from t to e, B = γ ‖D‖:
//               f_j = −A [ exp(−d/B − (n′Bθ)²) t + K exp(−d/B − (nBθ)²) n ],   K = sign(θ), +1 at θ = 0
//             (the paper's Eqs. 3-4). At θ = 0 (exact head-on) the paper's K is 0 and nobody turns;
//             K = +1 sends both to their right (a tie-break of ours; keeping right is the common habit).
//   contact   when two bodies overlap by δ = r + r_j − ‖x_j − x‖ > 0: f = k_c · δ · (−e), the body force
//             of Helbing, Farkas & Vicsek 2000 (k = 1.2·10⁵ kg/s² over m = 80 kg = 1500 s⁻²), with k_c
//             limited to 1/dt² so that the explicit step stays stable (the social force fades beside
//             an agent, θ → 90°, so without it a walker aiming past a standing body can graze it);
//   wall      f_wall = w_obst · exp(−(d_w − r) / σ) · unit(x − p_w), p_w the nearest point of the
//             nearest wall cell within `obstacle_range`, d_w = ‖x − p_w‖ (lightsfm's map obstacle),
//             plus the same for the nearest wall on the other side, (q − x)·(p_w − x) < 0 (ours:
//             between two walls the forces balance instead of flipping at the centre line).
//   robot     with `avoid_robot_body` (ours, on by default) the robot's body repels the same way,
//             w_obst · exp(−max(0, ‖x − x_r‖ − r_r − r) / σ) · unit(x − x_r) within `obstacle_range`
//             of its surface, unless the model ignores the robot (kNone). The social force fades
//             beside an agent (θ → 90°) and is off with kContactOnly, so without it humans walked
//             into a robot that stood or backed away, and a walker pushed by a wall towards a robot
//             waiting in a bay grazed it.
//
// d is the centre distance corrected for body size, d = max(0, ‖x_j − x‖ − (r + r_j − 2 r_ref)):
// exactly the paper's centre distance for two people of the reference radius (0.3 m), and an
// agent with a larger radius (the robot) repels from farther away. The robot is one more agent
// (map-frame velocity from its body-frame twist).
//
// Integration: v ← v + f·dt, capped at `max_speed` (1.3 v0, Weidmann's data as used by Helbing);
// x ← x + v·dt. An optional random force N(0, fluctuation²) per axis comes from sdk::Random.
// Hot-path safe: nothing here allocates, throws or logs.
#pragma once

#include <cmath>
#include <cstdint>

#include "hanav/costmap.hpp"
#include "hanav/human_model.hpp"
#include "hanav/params.hpp"
#include "hanav/sdk/random.hpp"
#include "hanav/status.hpp"
#include "hanav/types.hpp"

namespace hanav::plugins::human_models {

struct Vector2 {
  double x = 0.0;
  double y = 0.0;
  [[nodiscard]] double norm() const { return planar_norm(x, y); }
};
inline Vector2 operator+(Vector2 a, Vector2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vector2 operator-(Vector2 a, Vector2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vector2 operator*(double s, Vector2 a) { return {s * a.x, s * a.y}; }
inline Vector2& operator+=(Vector2& a, Vector2 b) { return a = a + b; }
inline double dot(Vector2 a, Vector2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vector2 a, Vector2 b) { return a.x * b.y - a.y * b.x; }
inline Vector2 position_of(const Pose2D& p) { return {p.x, p.y}; }
inline Vector2 position_of(const Point2D& p) { return {p.x, p.y}; }

struct SocialForceParameters {
  double relaxation_time = 0.5;       // τ, s
  double goal_weight = 1.0;           // w_goal
  double social_weight = 5.1;         // A, m/s²
  double lambda = 2.0;                // λ, weight of the relative velocity in D
  double gamma = 0.35;                // γ, B = γ ‖D‖
  double n = 2.0;                     // angular-force sharpness
  double n_prime = 3.0;               // velocity-force sharpness
  double reference_radius = 0.3;      // m, r_ref
  double interaction_range = 10.0;    // m, others farther than this (centre distance) are ignored
  double obstacle_weight = 10.0;      // m/s²
  double obstacle_sigma = 0.2;        // σ, m
  double obstacle_range = 1.0;        // m, walls searched within this distance of the centre
  bool robot_body = true;             // avoid_robot_body: the robot's body repels like a wall (below)
  int wall_cost = cost::kLethal;      // cells with this cost or more are walls
  double contact_stiffness = 1500.0;  // k_c, 1/s² (per metre of overlap), limited to 1/dt²
  double max_speed_factor = 1.3;      // speed cap = factor · v0
  double fluctuation = 0.0;           // m/s², std of the random force per axis
};

// Adds the parameters above (names as the fields) with their defaults and sources.
void add_social_force_parameters(ParamSchema& schema);
// Reads them back; `plugin` prefixes error messages.
Status read_social_force_parameters(const Params& params, const char* plugin, SocialForceParameters& out);

// Moussaïd 2009 interaction force on an agent at `position` moving at `velocity` from another.
Vector2 social_force(Vector2 position, Vector2 velocity, double radius, Vector2 other_position, Vector2 other_velocity,
                     double other_radius, const SocialForceParameters& p);

struct WallProbe {
  bool found = false;
  double distance = 0.0;  // m, from the centre to the nearest point of the nearest wall cell
  Vector2 away;           // unit vector from that point to the centre (zero if the centre is on it)
};
// The nearest wall cell (cost >= wall_cost) within `range` of `position`: a local scan of the
// cells of the square around it, so it costs (2·range/resolution)² reads whatever the map's size.
// With `away_from` non-zero, only wall points q with dot(q − position, away_from) < 0 count (the
// walls on the other side of a line through `position`).
WallProbe nearest_wall(const Costmap& map, Vector2 position, double range, int wall_cost, Vector2 away_from = {});

// Map-frame velocity of the robot (its twist is body-frame).
Vector2 robot_map_velocity(const RobotState& robot);

// Helbing 2000 body force on an agent overlapping another (zero when apart); stiffness as given.
Vector2 contact_force(Vector2 position, double radius, Vector2 other_position, double other_radius, double stiffness);

// Walking towards `target` at `speed` (zero when already there).
Vector2 desired_velocity_towards(Vector2 from, Vector2 target, double speed);

// Sets theta to the walking direction when moving faster than kHeadingMinSpeed (keeps it
// otherwise) and omega to the heading change over dt.
inline constexpr double kHeadingMinSpeed = 0.05;  // m/s
void update_heading(double previous_theta, double dt, HumanTrack& self);

// Which forces other agents exert on the walker: all of them by default; a model can keep only
// the contact force of one agent (it decided to deal with that one itself, e.g. wait behind it)
// or leave the robot out entirely (a human who ignores it).
enum class RobotInteraction : std::uint8_t { kFull, kContactOnly, kNone };
struct Interactions {
  RobotInteraction robot = RobotInteraction::kFull;
  int contact_only_human = -1;  // a human id (ids are positive): social force off, contact force on
};

class SocialForceWalker {
 public:
  void configure(const SocialForceParameters& parameters) { p_ = parameters; }
  void seed(std::uint64_t seed) { random_.seed(seed); }
  [[nodiscard]] const SocialForceParameters& parameters() const { return p_; }

  // Sum of the forces on `self` (m/s²) for a step of dt.
  Vector2 force(const HumanWorldView& world, const HumanTrack& self, double dt, Vector2 desired_velocity,
                const Interactions& interactions);
  // One step: velocity, position, heading and turn rate of `self` at t + dt. False on non-finite state.
  bool step(const HumanWorldView& world, double dt, Vector2 desired_velocity, double max_speed,
            const Interactions& interactions, HumanTrack& self);

 private:
  SocialForceParameters p_;
  sdk::Random random_;
};

// Zero velocity and turn rate (the model stands still).
inline void stand_still(HumanTrack& self) { self.velocity = Twist2D{}; }

}  // namespace hanav::plugins::human_models

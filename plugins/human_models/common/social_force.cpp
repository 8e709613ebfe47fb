#include "human_models/common/social_force.hpp"

#include <algorithm>
#include <string>

namespace hanav::plugins::human_models {

void add_social_force_parameters(ParamSchema& schema) {
  schema.add(ParamSpec::real("relaxation_time", 0.5)
                 .unit("s")
                 .range(0.01, 10.0)
                 .doc("tau: time to reach the desired velocity (Moussaid 2009; PySocialForce 0.5)"));
  schema.add(ParamSpec::real("goal_weight", 1.0)
                 .range(0.0, 100.0)
                 .doc("factor of the goal force (v_des - v) / tau (PySocialForce 1.0; lightsfm 2.0)"));
  schema.add(ParamSpec::real("social_weight", 5.1)
                 .unit("m/s^2")
                 .range(0.0, 100.0)
                 .doc("A: strength of the repulsion by other agents (PySocialForce and pedsim_ros 5.1)"));
  schema.add(ParamSpec::real("lambda", 2.0)
                 .range(0.0, 100.0)
                 .doc("weight of the relative velocity in the interaction vector (Moussaid 2009: 2.0)"));
  schema.add(ParamSpec::real("gamma", 0.35)
                 .range(0.001, 100.0)
                 .doc("interaction range B = gamma * |D| (Moussaid 2009: 0.35)"));
  schema.add(ParamSpec::real("n", 2.0).range(0.0, 100.0).doc("sharpness of the turning force (Moussaid 2009: 2)"));
  schema.add(
      ParamSpec::real("n_prime", 3.0).range(0.0, 100.0).doc("sharpness of the decelerating force (Moussaid 2009: 3)"));
  schema.add(ParamSpec::real("reference_radius", 0.3)
                 .unit("m")
                 .range(0.0, 5.0)
                 .doc("radius at which the social force uses the plain centre distance; larger agents repel earlier"));
  schema.add(ParamSpec::real("interaction_range", 10.0)
                 .unit("m")
                 .range(0.0, 1000.0)
                 .doc("agents farther than this (centre distance) are ignored"));
  schema.add(ParamSpec::real("obstacle_weight", 10.0)
                 .unit("m/s^2")
                 .range(0.0, 1000.0)
                 .doc("wall force factor in w * exp(-d / sigma) (lightsfm, PySocialForce: 10)"));
  schema.add(ParamSpec::real("obstacle_sigma", 0.2)
                 .unit("m")
                 .range(0.001, 10.0)
                 .doc("wall force decay length (lightsfm, PySocialForce: 0.2)"));
  schema.add(ParamSpec::real("obstacle_range", 1.0)
                 .unit("m")
                 .range(0.0, 10.0)
                 .doc("walls are searched within this distance of the centre (local scan of the map)"));
  schema.add(ParamSpec::boolean("avoid_robot_body", true)
                 .doc("the robot's body repels like a wall, w_obst exp(-gap / sigma) within obstacle_range of it "
                      "(and, as every agent force, within interaction_range of its centre), "
                      "unless the model ignores the robot (ours: the social force fades beside an agent, and humans "
                      "walked into a robot standing or backing away)"));
  schema.add(ParamSpec::integer("wall_cost", cost::kLethal)
                 .range(1, 255)
                 .doc("map cells with this cost or more are walls (254 lethal; 255 unknown counts too)"));
  schema.add(ParamSpec::real("contact_stiffness", 1500.0)
                 .unit("1/s^2")
                 .range(0.0, 1e6)
                 .doc("body force per metre of overlap (Helbing 2000: 1.2e5 kg/s^2 / 80 kg); limited to 1/dt^2"));
  schema.add(ParamSpec::real("max_speed_factor", 1.3)
                 .range(1.0, 10.0)
                 .doc("speed cap as a multiple of the desired speed (Helbing after Weidmann; PySocialForce 1.3)"));
  schema.add(ParamSpec::real("fluctuation", 0.0)
                 .unit("m/s^2")
                 .range(0.0, 100.0)
                 .doc("standard deviation per axis of a random force drawn every step (0: deterministic)"));
}

Status read_social_force_parameters(const Params& params, const char* plugin, SocialForceParameters& out) {
  SocialForceParameters p;
  p.relaxation_time = params.real("relaxation_time");
  p.goal_weight = params.real("goal_weight");
  p.social_weight = params.real("social_weight");
  p.lambda = params.real("lambda");
  p.gamma = params.real("gamma");
  p.n = params.real("n");
  p.n_prime = params.real("n_prime");
  p.reference_radius = params.real("reference_radius");
  p.interaction_range = params.real("interaction_range");
  p.obstacle_weight = params.real("obstacle_weight");
  p.obstacle_sigma = params.real("obstacle_sigma");
  p.obstacle_range = params.real("obstacle_range");
  p.robot_body = params.boolean("avoid_robot_body");
  p.wall_cost = static_cast<int>(params.integer("wall_cost"));
  p.contact_stiffness = params.real("contact_stiffness");
  p.max_speed_factor = params.real("max_speed_factor");
  p.fluctuation = params.real("fluctuation");
  const std::string prefix = std::string(plugin) + ": ";
  // The host checks ranges; a plugin built directly (tests, other hosts) gets the same guard here.
  if (!(p.relaxation_time > 0.0)) return Status::invalid(prefix + "relaxation_time must be > 0 s");
  if (!(p.gamma > 0.0)) return Status::invalid(prefix + "gamma must be > 0");
  if (!(p.obstacle_sigma > 0.0)) return Status::invalid(prefix + "obstacle_sigma must be > 0 m");
  if (!(p.max_speed_factor >= 1.0)) return Status::invalid(prefix + "max_speed_factor must be >= 1");
  if (p.wall_cost < 1 || p.wall_cost > 255) return Status::invalid(prefix + "wall_cost must be in 1..255");
  for (const double v :
       {p.goal_weight, p.social_weight, p.lambda, p.n, p.n_prime, p.reference_radius, p.interaction_range,
        p.obstacle_weight, p.contact_stiffness, p.obstacle_range, p.fluctuation}) {
    if (!(v >= 0.0) || !std::isfinite(v))
      return Status::invalid(prefix + "social-force weights, ranges and radii must be finite and >= 0");
  }
  out = p;
  return Status::ok();
}

Vector2 social_force(Vector2 position, Vector2 velocity, double radius, Vector2 other_position, Vector2 other_velocity,
                     double other_radius, const SocialForceParameters& p) {
  const Vector2 offset = other_position - position;
  const double centre_distance = offset.norm();
  if (centre_distance < 1e-9) return {};  // same point: no direction to push in
  const Vector2 e = (1.0 / centre_distance) * offset;
  const Vector2 interaction = p.lambda * (velocity - other_velocity) + e;  // D
  const double interaction_length = interaction.norm();
  if (interaction_length < 1e-9) return {};  // D = 0: the paper's t is undefined
  const Vector2 t = (1.0 / interaction_length) * interaction;
  const Vector2 normal{-t.y, t.x};
  const double theta = std::atan2(cross(t, e), dot(t, e));
  const double b = p.gamma * interaction_length;
  const double d = std::max(0.0, centre_distance - (radius + other_radius - 2.0 * p.reference_radius));
  const double k = theta < 0.0 ? -1.0 : 1.0;
  const double along = std::exp(-d / b - (p.n_prime * b * theta) * (p.n_prime * b * theta));
  const double across = std::exp(-d / b - (p.n * b * theta) * (p.n * b * theta));
  return -p.social_weight * (along * t + (k * across) * normal);
}

Vector2 contact_force(Vector2 position, double radius, Vector2 other_position, double other_radius, double stiffness) {
  const Vector2 offset = position - other_position;
  const double centre_distance = offset.norm();
  const double overlap = radius + other_radius - centre_distance;
  if (overlap <= 0.0 || centre_distance < 1e-9) return {};
  return (stiffness * overlap / centre_distance) * offset;
}

WallProbe nearest_wall(const Costmap& map, Vector2 position, double range, int wall_cost, Vector2 away_from) {
  WallProbe probe;
  const double resolution = map.resolution();
  if (map.size_x() == 0 || map.size_y() == 0 || !(resolution > 0.0) || !(range > 0.0)) return probe;
  const GridGeometry& g = map.geometry();
  const auto cell = [&](double v, double origin, unsigned size) {
    return floor_to_int((v - origin) / resolution, 0, static_cast<int>(size) - 1);
  };
  const int min_x = cell(position.x - range, g.origin_x, g.size_x);
  const int max_x = cell(position.x + range, g.origin_x, g.size_x);
  const int min_y = cell(position.y - range, g.origin_y, g.size_y);
  const int max_y = cell(position.y + range, g.origin_y, g.size_y);
  const std::uint8_t* cells = map.cells().data();
  const bool filtered = away_from.x != 0.0 || away_from.y != 0.0;
  double best = range;
  Vector2 best_point;
  for (int my = min_y; my <= max_y; ++my) {
    const double y0 = g.origin_y + my * resolution;
    const double ny = std::clamp(position.y, y0, y0 + resolution);  // nearest point of the cell's square
    const double dy = position.y - ny;
    if (std::abs(dy) > best) continue;
    const std::size_t row = static_cast<std::size_t>(my) * g.size_x;
    for (int mx = min_x; mx <= max_x; ++mx) {
      if (cells[row + static_cast<std::size_t>(mx)] < wall_cost) continue;
      const double x0 = g.origin_x + mx * resolution;
      const double nx = std::clamp(position.x, x0, x0 + resolution);
      const double dist = planar_norm(position.x - nx, dy);
      if (filtered && (nx - position.x) * away_from.x + (ny - position.y) * away_from.y >= 0.0) continue;
      if (dist < best || (!probe.found && dist <= best)) {
        best = dist;
        best_point = {nx, ny};
        probe.found = true;
      }
    }
  }
  if (!probe.found) return probe;
  probe.distance = best;
  if (best > 1e-9) {
    probe.away = (1.0 / best) * (position - best_point);
  } else {
    // The centre lies inside a wall cell: push out through the nearest side of that cell.
    int mx = 0;
    int my = 0;
    map.world_to_map(position.x, position.y, mx, my);
    const Point2D c = map.map_to_world(mx, my);
    const Vector2 from_centre = position - Vector2{c.x, c.y};
    const double len = from_centre.norm();
    if (len > 1e-9) probe.away = (1.0 / len) * from_centre;
  }
  return probe;
}

Vector2 robot_map_velocity(const RobotState& robot) {
  const double c = std::cos(robot.pose.theta);
  const double s = std::sin(robot.pose.theta);
  return {c * robot.velocity.vx - s * robot.velocity.vy, s * robot.velocity.vx + c * robot.velocity.vy};
}

Vector2 desired_velocity_towards(Vector2 from, Vector2 target, double speed) {
  const Vector2 to = target - from;
  const double len = to.norm();
  if (len < 1e-9 || !(speed > 0.0)) return {};
  return (speed / len) * to;
}

void update_heading(double previous_theta, double dt, HumanTrack& self) {
  const double speed = planar_norm(self.velocity.vx, self.velocity.vy);
  if (speed > kHeadingMinSpeed) self.pose.theta = std::atan2(self.velocity.vy, self.velocity.vx);
  self.velocity.omega = dt > 0.0 ? normalize_angle(self.pose.theta - previous_theta) / dt : 0.0;
}

Vector2 SocialForceWalker::force(const HumanWorldView& world, const HumanTrack& self, double dt,
                                 Vector2 desired_velocity, const Interactions& interactions) {
  const double stiffness = dt > 0.0 ? std::min(p_.contact_stiffness, 1.0 / (dt * dt)) : 0.0;
  const Vector2 x = position_of(self.pose);
  const Vector2 v{self.velocity.vx, self.velocity.vy};
  Vector2 f = (p_.goal_weight / p_.relaxation_time) * (desired_velocity - v);
  const double range2 = p_.interaction_range * p_.interaction_range;
  for (const HumanTrack& other : world.humans) {
    if (other.id == self.id) continue;
    const Vector2 xo = position_of(other.pose);
    const Vector2 dx = xo - x;
    if (dot(dx, dx) > range2) continue;
    if (other.id != interactions.contact_only_human)
      f += social_force(x, v, self.radius, xo, {other.velocity.vx, other.velocity.vy}, other.radius, p_);
    f += contact_force(x, self.radius, xo, other.radius, stiffness);
  }
  if (interactions.robot != RobotInteraction::kNone) {
    const Vector2 xr = position_of(world.robot.pose);
    const Vector2 dx = xr - x;
    if (dot(dx, dx) <= range2) {
      if (interactions.robot == RobotInteraction::kFull)
        f += social_force(x, v, self.radius, xr, robot_map_velocity(world.robot), world.robot_radius, p_);
      const double centre_distance = dx.norm();
      const double gap = centre_distance - world.robot_radius - self.radius;
      if (p_.robot_body && centre_distance > 1e-9 && gap < p_.obstacle_range)
        f += (-p_.obstacle_weight * std::exp(-std::max(gap, 0.0) / p_.obstacle_sigma) / centre_distance) * dx;
      f += contact_force(x, self.radius, xr, world.robot_radius, stiffness);
    }
  }
  if (world.map != nullptr && p_.obstacle_weight > 0.0) {
    // The nearest wall, and the nearest one on the other side of it (ours): between two walls (a
    // corridor, a door) the forces balance; with the nearest alone the push flipped from one wall to
    // the other at the centre line, and a human standing in a 1.1 m corridor chattered sideways at
    // ±0.15 m/s (which a tracker reads as walking).
    const WallProbe wall = nearest_wall(*world.map, x, p_.obstacle_range, p_.wall_cost);
    if (wall.found) {
      f += (p_.obstacle_weight * std::exp(-(wall.distance - self.radius) / p_.obstacle_sigma)) * wall.away;
      const WallProbe other = wall.away.norm() > 0.0
                                  ? nearest_wall(*world.map, x, p_.obstacle_range, p_.wall_cost, -1.0 * wall.away)
                                  : WallProbe{};
      if (other.found)
        f += (p_.obstacle_weight * std::exp(-(other.distance - self.radius) / p_.obstacle_sigma)) * other.away;
    }
  }
  if (p_.fluctuation > 0.0) {
    const double fx = random_.normal(0.0, p_.fluctuation);
    const double fy = random_.normal(0.0, p_.fluctuation);
    f += Vector2{fx, fy};
  }
  return f;
}

bool SocialForceWalker::step(const HumanWorldView& world, double dt, Vector2 desired_velocity, double max_speed,
                             const Interactions& interactions, HumanTrack& self) {
  const Vector2 f = force(world, self, dt, desired_velocity, interactions);
  Vector2 v = Vector2{self.velocity.vx, self.velocity.vy} + dt * f;  // semi-implicit Euler: v first
  const double speed = v.norm();
  if (speed > max_speed) v = (max_speed / speed) * v;
  if (!std::isfinite(v.x) || !std::isfinite(v.y)) return false;
  const double previous_theta = self.pose.theta;
  self.pose.x += dt * v.x;  // ... then x with the new v
  self.pose.y += dt * v.y;
  self.velocity.vx = v.x;
  self.velocity.vy = v.y;
  update_heading(previous_theta, dt, self);
  return std::isfinite(self.pose.x) && std::isfinite(self.pose.y);
}

}  // namespace hanav::plugins::human_models

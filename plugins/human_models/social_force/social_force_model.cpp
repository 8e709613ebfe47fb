#include "social_force_model.hpp"

#include <cmath>
#include <cstdio>

namespace hanav::plugins {

using human_models::Vector2;

ParamSchema SocialForceModel::schema() {
  ParamSchema schema;
  human_models::add_social_force_parameters(schema);
  schema.add(ParamSpec::real("goal_tolerance", 0.3)
                 .unit("m")
                 .range(0.01, 10.0)
                 .doc("the final goal is reached within this distance; the human then stands still"));
  schema.add(ParamSpec::real("waypoint_tolerance", 0.5)
                 .unit("m")
                 .range(0.01, 10.0)
                 .doc("a waypoint counts as passed within this distance"));
  return schema;
}

Status SocialForceModel::configure(const Params& params, PluginHost& /*host*/) {
  human_models::SocialForceParameters p;
  if (Status s = human_models::read_social_force_parameters(params, "social_force", p); !s) return s;
  goal_tolerance_ = params.real("goal_tolerance");
  waypoint_tolerance_ = params.real("waypoint_tolerance");
  if (!(goal_tolerance_ > 0.0) || !(waypoint_tolerance_ > 0.0))
    return Status::invalid("social_force: goal_tolerance and waypoint_tolerance must be > 0 m");
  walker_.configure(p);
  configured_ = true;
  return Status::ok();
}

Status SocialForceModel::reset(const HumanAgent& agent, std::uint64_t seed) {
  if (!configured_) return {StatusCode::kFailedPrecondition, "social_force: reset called before configure"};
  if (!(agent.speed >= 0.0) || !std::isfinite(agent.speed)) {
    char text[128];
    std::snprintf(text, sizeof text, "social_force: human %d has speed %g; the desired speed must be >= 0 m/s",
                  agent.id, agent.speed);
    return Status::invalid(text);
  }
  if (!(agent.radius > 0.0)) return Status::invalid("social_force: the human's radius must be > 0 m");
  goals_.reset(agent);
  speed_ = agent.speed;
  walker_.seed(seed);
  finished_ = goals_.empty();
  reset_ = true;
  return Status::ok();
}

bool SocialForceModel::step(const HumanWorldView& world, double dt, HumanTrack& self) {
  if (!reset_ || !(dt > 0.0)) return false;
  if (!finished_) {
    goals_.advance({self.pose.x, self.pose.y}, waypoint_tolerance_, goal_tolerance_);
    finished_ = goals_.done();
  }
  if (finished_) {
    human_models::stand_still(self);
    return true;
  }
  const Vector2 target = human_models::position_of(goals_.current());
  const Vector2 desired = human_models::desired_velocity_towards(human_models::position_of(self.pose), target, speed_);
  if (!walker_.step(world, dt, desired, walker_.parameters().max_speed_factor * speed_, {}, self)) return false;
  goals_.advance({self.pose.x, self.pose.y}, waypoint_tolerance_, goal_tolerance_);
  if (goals_.done()) {
    finished_ = true;
    human_models::stand_still(self);
  }
  return true;
}

}  // namespace hanav::plugins

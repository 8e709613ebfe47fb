#include "static_human.hpp"

#include <cmath>
#include <string>

namespace hanav::plugins {

ParamSchema StaticHuman::schema() { return {}; }

Status StaticHuman::configure(const Params& /*params*/, PluginHost& /*host*/) { return Status::ok(); }

Status StaticHuman::reset(const HumanAgent& agent, std::uint64_t /*seed*/) {
  if (!std::isfinite(agent.start.x) || !std::isfinite(agent.start.y) || !std::isfinite(agent.start.theta))
    return Status::invalid("static: human " + std::to_string(agent.id) + " has a start pose that is not finite");
  pose_ = {agent.start.x, agent.start.y, normalize_angle(agent.start.theta)};
  return Status::ok();
}

bool StaticHuman::step(const HumanWorldView& /*world*/, double /*dt*/, HumanTrack& self) {
  self.pose = pose_;
  self.velocity = Twist2D{};
  return true;
}

}  // namespace hanav::plugins

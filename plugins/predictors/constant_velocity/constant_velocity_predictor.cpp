#include "constant_velocity_predictor.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace hanav::plugins {

ParamSchema ConstantVelocityPredictor::schema() {
  return {ParamSpec::boolean("use_turn_rate", false).doc("follow an arc from the tracked turn rate instead of a line"),
          ParamSpec::real("max_turn_rate", 2.0).unit("rad/s").range(0.0, 20.0)
              .doc("tracked turn rates are clamped to this (arc mode)"),
          ParamSpec::boolean("heading_from_velocity", true)
              .doc("predicted headings follow the direction of motion (else the tracked heading)"),
          ParamSpec::real("still_speed", 0.05).unit("m/s").range(0.0, 10.0)
              .doc("a human slower than this is predicted to stand still"),
          ParamSpec::integer("max_points", 1000).range(2, 100000).doc("at most this many poses per prediction")};
}

Status ConstantVelocityPredictor::configure(const Params& params, PluginHost& /*host*/) {
  use_turn_rate_ = params.boolean("use_turn_rate");
  max_turn_rate_ = params.real("max_turn_rate");
  heading_from_velocity_ = params.boolean("heading_from_velocity");
  still_speed_ = params.real("still_speed");
  max_points_ = static_cast<int>(params.integer("max_points"));
  return Status::ok();
}

namespace {
bool finite(const HumanTrack& h) {
  return std::isfinite(h.pose.x) && std::isfinite(h.pose.y) && std::isfinite(h.pose.theta) &&
         std::isfinite(h.velocity.vx) && std::isfinite(h.velocity.vy) && std::isfinite(h.velocity.omega);
}
}  // namespace

Status ConstantVelocityPredictor::predict(const PredictionRequest& request, std::vector<HumanPrediction>& out) {
  out.resize(request.human_ids.size());
  if (request.world == nullptr || !(request.dt_s > 0.0) || !(request.horizon_s >= 0.0) || !std::isfinite(request.horizon_s)) {
    for (HumanPrediction& p : out) p.path.clear();
    return Status::invalid("constant_velocity: the request needs a world, dt_s > 0 and a finite horizon_s >= 0");
  }
  const int points = std::clamp(static_cast<int>(std::floor(request.horizon_s / request.dt_s + 1e-9)) + 1, 2, max_points_);
  int missing = 0;
  int first_missing = 0;
  for (std::size_t i = 0; i < request.human_ids.size(); ++i) {
    HumanPrediction& p = out[i];
    p.human_id = request.human_ids[i];
    p.path.clear();
    const auto it = std::find_if(request.world->humans.begin(), request.world->humans.end(),
                                 [&](const HumanTrack& h) { return h.id == p.human_id; });
    if (it == request.world->humans.end() || !finite(*it)) {
      if (missing++ == 0) first_missing = p.human_id;
      continue;
    }
    const HumanTrack& h = *it;
    double vx = h.velocity.vx;
    double vy = h.velocity.vy;
    const double speed = std::hypot(vx, vy);
    const bool still = speed < still_speed_;
    if (still) vx = vy = 0.0;
    const double omega = use_turn_rate_ && !still ? std::clamp(h.velocity.omega, -max_turn_rate_, max_turn_rate_) : 0.0;
    const double heading0 = heading_from_velocity_ && !still ? std::atan2(vy, vx) : h.pose.theta;
    p.path.reserve(static_cast<std::size_t>(points));
    for (int k = 0; k < points; ++k) {
      const double t = k * request.dt_s;
      TimedPose tp;
      tp.t = t;
      if (std::abs(omega) < 1e-6) {
        tp.pose = {h.pose.x + t * vx, h.pose.y + t * vy, normalize_angle(heading0)};
        tp.velocity = {vx, vy, 0.0};
      } else {
        // v(s) = R(ω s) v  =>  ∫0^t v(s) ds = (1/ω) [ sin(ωt)  cos(ωt)-1 ; 1-cos(ωt)  sin(ωt) ] v
        const double s = std::sin(omega * t), c = std::cos(omega * t);
        const double dx = (s * vx + (c - 1.0) * vy) / omega;
        const double dy = ((1.0 - c) * vx + s * vy) / omega;
        tp.pose = {h.pose.x + dx, h.pose.y + dy, normalize_angle(heading0 + omega * t)};
        tp.velocity = {c * vx - s * vy, s * vx + c * vy, omega};
      }
      p.path.push_back(tp);
    }
  }
  if (missing > 0) {
    return Status::not_found("constant_velocity: human " + std::to_string(first_missing) +
                               (missing > 1 ? " and " + std::to_string(missing - 1) + " more" : std::string()) +
                               " not tracked (or with NaN values): no prediction");
  }
  return Status::ok();
}

}  // namespace hanav::plugins

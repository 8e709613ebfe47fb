#include "dds_odometry_source.hpp"

#include <cmath>
#include <cstdio>

#include "common/odometry.hpp"

namespace hanav::plugins {

ParamSchema DdsOdometrySource::schema() {
  ParamSchema schema;
  sources::add_connection_params(schema, "rt/odom", true);
  sources::add_odometry_params(schema, "odom");
  schema.add(ParamSpec::real("stale_after_s", 0.5)
                 .unit("s")
                 .range(0.0, 60.0)
                 .doc("no valid sample for this long (> 0): the robot is left unchanged (kDeadlineExceeded)"));
  schema.add(ParamSpec::real("max_speed", 5.0).unit("m/s").range(0.0, 100.0).doc("faster samples (planar) are refused"));
  schema.add(ParamSpec::real("max_turn_rate", 10.0)
                 .unit("rad/s")
                 .range(0.0, 100.0)
                 .doc("samples turning faster are refused"));
  return schema;
}

Status DdsOdometrySource::configure(const Params& params, PluginHost& host) {
  instance_ = std::string(host.instance_name());
  stale_after_s_ = params.real("stale_after_s");
  if (!(stale_after_s_ > 0.0 && stale_after_s_ <= 60.0)) {
    return Status::invalid(instance_ + ": stale_after_s must be in (0, 60]");
  }
  const double max_speed = params.real("max_speed");
  const double max_turn_rate = params.real("max_turn_rate");
  if (!(max_speed >= 0.0 && max_speed <= 100.0) || !(max_turn_rate >= 0.0 && max_turn_rate <= 100.0)) {
    return Status::invalid(instance_ + ": max_speed and max_turn_rate must be in [0, 100]");
  }
  if (Status s = filter_.configure(params, instance_, max_speed, max_turn_rate); !s) return s;
  return sources::open_connection(params, instance_, participant_, reader_);
}

Status DdsOdometrySource::poll(double now, WorldSnapshot& world) {
  if (!reader_.is_open()) return {StatusCode::kFailedPrecondition, instance_ + ": poll before configure"};
  std::int64_t refused = 0;
  const char* why = "";
  reader_.take_all([&](const nav_msgs_msg_dds__Odometry_& msg, const dds_sample_info_t& info) {
    RobotState state;
    const char* reason = filter_.accept(msg, info.publication_handle, now, stale_after_s_, state);
    if (reason != nullptr) {
      why = reason;
      ++refused;
      return;
    }
    latest_ = state;
    received_at_ = now;
    received_ = true;
    ++accepted_;
  });
  rejected_ += refused;
  // Messages are built only when something is wrong (a healthy poll does not allocate).
  const auto refusals = [&] {
    return "refused " + std::to_string(refused) + " odometry sample(s) (" + std::to_string(rejected_) +
           " in all), the last for " + why + " (frame_id must be '" + filter_.frame_id() + "')";
  };
  if (!received_) {
    return {StatusCode::kDeadlineExceeded,
            instance_ + ": no odometry yet" + (refused > 0 ? "; " + refusals() : std::string())};
  }
  const double age = now - received_at_;
  if (!(age >= 0.0 && age <= stale_after_s_)) {
    char when[64];
    if (age >= 0.0) {
      std::snprintf(when, sizeof when, "last %.3g s ago", age);
    } else if (age < 0.0) {
      std::snprintf(when, sizeof when, "the clock went back %.3g s before the last", -age);
    } else {
      std::snprintf(when, sizeof when, "now is not finite");
    }
    return {StatusCode::kDeadlineExceeded, instance_ + ": stale odometry (" + when + ")" +
                                               (refused > 0 ? "; " + refusals() : std::string())};
  }
  world.robot = latest_;
  world.robot.stamp = received_at_;
  if (refused > 0) return Status::invalid(instance_ + ": " + refusals());
  return Status::ok();
}

}  // namespace hanav::plugins

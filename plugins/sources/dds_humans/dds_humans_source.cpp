#include "dds_humans_source.hpp"

#include <algorithm>
#include <cmath>

#include "common/dds_source.hpp"
#include "hanav/dds/ros_conversions.hpp"

namespace hanav::plugins {

ParamSchema DdsHumansSource::schema() {
  ParamSchema schema;
  sources::add_connection_params(schema, "rt/tracked_humans", true);
  schema.add(ParamSpec::string("frame_id", "map").doc("messages in another frame are refused"));
  schema.add(ParamSpec::real("stale_after_s", 0.5)
                 .unit("s")
                 .range(0.001, 3600.0)
                 .doc("no message for this long: no humans (kDeadlineExceeded)"));
  schema.add(ParamSpec::real("max_speed", 5.0).unit("m/s").range(0.0, 100.0).doc("faster humans are refused"));
  schema.add(ParamSpec::real("max_radius", 2.0).unit("m").range(0.01, 100.0).doc("larger radii are refused"));
  schema.add(ParamSpec::integer("max_humans", 256).range(1, 10000).doc("a message with more humans is refused whole"));
  sources::add_stamp_params(schema);
  return schema;
}

Status DdsHumansSource::configure(const Params& params, PluginHost& host) {
  instance_ = std::string(host.instance_name());
  frame_id_ = params.string("frame_id");
  stale_after_s_ = params.real("stale_after_s");
  max_speed_ = params.real("max_speed");
  max_radius_ = params.real("max_radius");
  if (!(stale_after_s_ > 0.0) || !std::isfinite(stale_after_s_) || !(max_speed_ >= 0.0) || !std::isfinite(max_speed_) ||
      !(max_radius_ > 0.0) || !std::isfinite(max_radius_)) {
    return Status::invalid(instance_ + ": stale_after_s, max_speed and max_radius must be finite and > 0");
  }
  max_humans_ = params.integer("max_humans");
  if (max_humans_ < 1 || max_humans_ > 10000) return Status::invalid(instance_ + ": max_humans must be in 1..10000");
  latest_.reserve(static_cast<std::size_t>(max_humans_));
  if (Status s = stamps_.configure(params, instance_); !s) return s;
  return sources::open_connection(params, instance_, participant_, reader_);
}

std::int64_t DdsHumansSource::accept(const hanav_msgs_msg_dds__TrackedHumans_& msg, const char*& why) {
  latest_.clear();
  std::int64_t left_out = 0;
  const std::uint32_t n = msg.humans_._length;
  for (std::uint32_t i = 0; i < n; ++i) {
    const hanav_msgs_msg_dds__TrackedHuman_& h = msg.humans_._buffer[i];
    const auto& p = h.pose_.position_;
    const auto& v = h.velocity_;
    const double yaw = dds::yaw_of(h.pose_.orientation_);
    const double speed = std::hypot(v.linear_.x_, v.linear_.y_);
    // An id used twice in one message: every human with it is left out (which one is right?).
    bool repeated = false;
    for (std::uint32_t j = 0; j < n && !repeated; ++j) repeated = j != i && msg.humans_._buffer[j].id_ == h.id_;
    if (h.id_ <= 0 || repeated) {
      why = "an id that is not positive or repeats in the message";
    } else if (!std::isfinite(p.x_) || !std::isfinite(p.y_) || !std::isfinite(yaw)) {
      why = "a pose that is not finite (or a zero quaternion)";
    } else if (!(speed <= max_speed_) || !std::isfinite(v.angular_.z_)) {
      why = "a velocity that is not finite or above max_speed";
    } else if (!(h.radius_ > 0.0 && h.radius_ <= max_radius_)) {
      why = "a radius outside (0, max_radius]";
    } else {
      HumanTrack track;
      track.id = h.id_;
      track.pose = {p.x_, p.y_, yaw};
      track.velocity = {v.linear_.x_, v.linear_.y_, v.angular_.z_};
      track.radius = h.radius_;
      latest_.push_back(track);
      continue;
    }
    ++left_out;
  }
  return left_out;
}

Status DdsHumansSource::poll(double now, WorldSnapshot& world) {
  if (!reader_.is_open()) return {StatusCode::kFailedPrecondition, instance_ + ": poll before configure"};
  std::int64_t refused = 0;
  const char* why = "";
  reader_.take_all([&](const hanav_msgs_msg_dds__TrackedHumans_& msg, const dds_sample_info_t& info) {
    const char* problem = nullptr;
    if (msg.header_.frame_id_ == nullptr || frame_id_ != msg.header_.frame_id_ ||
        msg.humans_._length > static_cast<std::uint32_t>(max_humans_)) {
      problem = "a message in another frame or with more than max_humans humans";
    } else if (const char* stamp = stamps_.problem(msg.header_.stamp_); stamp != nullptr) {
      problem = stamp;
    } else if (!writers_.accept(info.publication_handle, now, stale_after_s_)) {
      problem = "a second publisher on the topic (the first one is followed while it talks)";
    }
    if (problem != nullptr) {
      ++rejected_messages_;
      ++refused;
      why = problem;
      return;
    }
    ++messages_;
    const std::int64_t left_out = accept(msg, why);
    rejected_humans_ += left_out;
    refused += left_out;
    received_at_ = now;
    received_ = true;
  });
  world.humans.clear();
  // Short fixed messages (no allocation each cycle while no tracker is there).
  const auto refusals = [&] {  // built only when something was refused (rare)
    return "; left out " + std::to_string(refused) + " sample(s) (" + std::to_string(rejected_messages_ + rejected_humans_) +
           " in all), the last for " + why;
  };
  if (!received_) {
    if (refused > 0) return {StatusCode::kDeadlineExceeded, "no humans yet" + refusals()};
    return {StatusCode::kDeadlineExceeded, "no humans yet"};
  }
  const double age = now - received_at_;
  if (!(age >= 0.0 && age <= stale_after_s_)) {
    if (refused > 0) return {StatusCode::kDeadlineExceeded, "stale humans" + refusals()};
    return {StatusCode::kDeadlineExceeded, "stale humans"};
  }
  for (HumanTrack h : latest_) {
    h.stamp = received_at_;
    world.humans.push_back(h);
  }
  if (refused > 0) {
    return Status::invalid(instance_ + ":" + refusals().substr(1));  // ": left out …"
  }
  return Status::ok();
}

}  // namespace hanav::plugins

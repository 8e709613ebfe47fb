// What the DDS source plugins (dds_goal, dds_humans, dds_odometry) share, and the pepper driver
// with them: the connection parameters (domain, configuration, topic, reliability, depth), opening
// the participant and the reader from them, the stamp checks and the one-writer lock.
#pragma once

#include <chrono>
#include <cmath>
#include <cstdint>
#include <string>
#include <thread>

#include "hanav/dds/dds.hpp"
#include "hanav/dds/participant_params.hpp"
#include "hanav/dds/ros_conversions.hpp"
#include "hanav/params.hpp"
#include "hanav/plugin.hpp"

namespace hanav::plugins::sources {

// Adds domain, config, topic (default `topic`), reliable, depth, wait_for_writers_s to `schema`.
inline void add_connection_params(ParamSchema& schema, const std::string& topic, bool reliable) {
  dds::add_participant_params(schema);
  schema.add(ParamSpec::string("topic", topic).doc("DDS topic (ROS 2 name with the rt/ prefix)"));
  schema.add(ParamSpec::boolean("reliable", reliable).doc("RELIABLE or BEST_EFFORT (a reliable reader does not match a best-effort writer)"));
  schema.add(ParamSpec::integer("depth", 10).range(1, 1000).doc("KEEP_LAST history depth"));
  schema.add(ParamSpec::real("wait_for_writers_s", 0.0)
                 .unit("s")
                 .range(0.0, 60.0)
                 .doc("configure waits up to this long for a writer of the topic (0: do not wait)"));
}

// Adds max_future_s and max_age_s: the checks of a sample's header stamp against this machine's
// wall clock (ROS stamps are the sender's wall time).
inline void add_stamp_params(ParamSchema& schema) {
  schema.add(ParamSpec::real("max_future_s", 0.5)
                 .unit("s")
                 .range(0.0, 3600.0)
                 .doc("a header stamp further ahead of this machine's clock is refused (clock skew allowed)"));
  schema.add(ParamSpec::real("max_age_s", 10.0)
                 .unit("s")
                 .range(0.0, 1e9)
                 .doc("a header stamp older than this is refused (0: no limit); a zero stamp is unstamped and accepted"));
}

// The stamp checks of add_stamp_params. A zero stamp means "unstamped" (as tf2's time 0) and passes.
class StampCheck {
 public:
  Status configure(const Params& params, const std::string& instance) {
    max_future_s_ = params.real("max_future_s");
    max_age_s_ = params.real("max_age_s");
    if (!(max_future_s_ >= 0.0) || !std::isfinite(max_future_s_) || !(max_age_s_ >= 0.0) || !std::isfinite(max_age_s_)) {
      return Status::invalid(instance + ": max_future_s and max_age_s must be finite and >= 0");
    }
    return Status::ok();
  }
  // Why `stamp` is refused, or nullptr when it is fine.
  [[nodiscard]] const char* problem(const builtin_interfaces_msg_dds__Time_& stamp) const {
    if (stamp.sec_ == 0 && stamp.nanosec_ == 0) return nullptr;
    const double t = static_cast<double>(stamp.sec_) + 1e-9 * static_cast<double>(stamp.nanosec_);
    const double now = hanav::dds::wall_seconds();
    if (t > now + max_future_s_) return "a time stamp from the future (beyond max_future_s)";
    if (max_age_s_ > 0.0 && t < now - max_age_s_) return "a time stamp from the far past (older than max_age_s)";
    return nullptr;
  }

 private:
  double max_future_s_ = 0.5;
  double max_age_s_ = 10.0;
};

// One writer at a time: the first writer heard is followed; samples of any other writer are
// refused while it keeps talking, and followed once it has been silent for `stale_s` (a tracker
// that restarts comes back as a new writer). Two trackers on one topic would otherwise interleave
// their people every cycle.
class WriterLock {
 public:
  // True when a sample of `writer` (its publication handle) at host time `now` is to be used.
  bool accept(dds_instance_handle_t writer, double now, double stale_s) {
    const double silent = now - last_;  // a clock that went back counts as silent, as the sources' staleness
    if (writer_ == 0 || writer == writer_ || !(silent >= 0.0 && silent <= stale_s)) {
      writer_ = writer;
      last_ = now;
      return true;
    }
    return false;
  }

 private:
  dds_instance_handle_t writer_ = 0;
  double last_ = 0.0;
};

// Opens `participant` and `reader` as the parameters say; errors name the instance.
template <class T>
Status open_connection(const Params& params, const std::string& instance, dds::Participant& participant,
                       dds::Reader<T>& reader) {
  const std::int64_t depth = params.integer("depth");
  if (depth < 1 || depth > 1000) return Status::invalid(instance + ": depth must be in 1..1000");
  const std::string topic = params.string("topic");
  if (Status s = dds::open_participant(params, instance, participant); !s) return s;
  if (Status s = reader.open(participant, topic, {params.boolean("reliable"), static_cast<std::int32_t>(depth), false});
      !s) {
    return Status(s.code(), instance + ": topic '" + topic + "': " + s.message());
  }
  const double wait_s = params.real("wait_for_writers_s");
  const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(wait_s);
  while (wait_s > 0.0 && reader.matched_writers() < 1 && std::chrono::steady_clock::now() < end) {
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return Status::ok();
}

}  // namespace hanav::plugins::sources

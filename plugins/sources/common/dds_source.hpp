// What the DDS source plugins (dds_goal, dds_humans) share: the connection parameters (domain,
// configuration, topic, reliability, depth) and opening the participant and the reader from them.
#pragma once

#include <chrono>
#include <cstdint>
#include <string>
#include <thread>

#include "hanav/dds/dds.hpp"
#include "hanav/dds/participant_params.hpp"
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

// Takes every sample waiting, oldest first (dds::Reader::take_all).
template <class T, class F>
void take_all(dds::Reader<T>& reader, F&& f) {
  reader.take_all(f);
}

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

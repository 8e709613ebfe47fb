// The parameters every DDS plugin (dds_publisher, dds_goal, dds_humans) shares to reach a domain:
// `domain` and `config`, and opening the participant from them. One definition, so that their
// range, default (loopback only) and errors agree.
#pragma once

#include <cstdint>
#include <string>

#include "hanav/dds/dds.hpp"
#include "hanav/params.hpp"

namespace hanav::dds {

inline void add_participant_params(ParamSchema& schema) {
  schema.add(ParamSpec::integer("domain", 0)
                 .range(0, static_cast<double>(kMaxDomainId))
                 .doc("DDS domain id (ROS_DOMAIN_ID; ROS 2's default is 0)"));
  schema.add(ParamSpec::string("config", "")
                 .doc("Cyclone DDS configuration (XML text or a file:// URI); empty: loopback only (configs/dds/loopback.xml)"));
}

// Opens `participant` on `domain` with `config` (empty: kLoopbackConfig); errors name `instance`.
inline Status open_participant(const Params& params, const std::string& instance, Participant& participant) {
  const std::int64_t domain = params.integer("domain");
  if (domain < 0 || domain > kMaxDomainId) {
    return Status::invalid(instance + ": domain must be in 0.." + std::to_string(kMaxDomainId));
  }
  const std::string config = params.string("config");
  Status s = participant.open(static_cast<std::uint32_t>(domain), config.empty() ? kLoopbackConfig : config);
  return s ? s : Status(s.code(), instance + ": " + s.message());
}

}  // namespace hanav::dds

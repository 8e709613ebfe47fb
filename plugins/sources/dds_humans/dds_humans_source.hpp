// `dds_humans` source: the tracked humans from a hanav_msgs/TrackedHumans topic (rt/tracked_humans),
// e.g. from a motion-capture bridge such as the paper's OptiTrack at 10 Hz.
//
// `poll` takes every message waiting and keeps the last one in `frame_id` (messages in another frame
// or with more than `max_humans` humans are refused whole). Each human of it is checked: id > 0 and
// not used twice in the message (both are left out), a finite
// position and a finite non-zero orientation quaternion, a finite velocity of at most `max_speed`,
// a finite radius in (0, `max_radius`]; a human failing any check is left out and counted. The
// message's state field is ignored: the tracker reports what a tracker knows, the mode policy
// assesses the states. The world's humans become that message's humans, stamped with the host time
// they arrived at. When no message has arrived for `stale_after_s` (or none yet), the world has no
// humans and `poll` returns kDeadlineExceeded ("stale humans", "no humans yet"): the planner treats
// them as absent rather than as where they were. The age is `now` minus the `now` of the poll that
// received the message: host time, simulated in `hanav run`. Refused samples give kInvalidArgument for that poll (the accepted ones are used;
// without current humans the kDeadlineExceeded message names the refusals too).
// A message whose header stamp is ahead of this machine's wall clock by more than max_future_s, or
// older than max_age_s, is refused whole (a zero stamp is "unstamped" and accepted). With two
// publishers on the topic the first one heard is followed and the other's messages are refused
// until the first has been silent for stale_after_s (then a restarted tracker, a new writer, is
// followed; its reused ids are taken as they are).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "common/dds_source.hpp"
#include "hanav/dds/dds.hpp"
#include "hanav/params.hpp"
#include "hanav/source.hpp"

namespace hanav::plugins {

class DdsHumansSource final : public Source {
 public:
  static ParamSchema schema();

  Status configure(const Params& params, PluginHost& host) override;
  Status poll(double now, WorldSnapshot& world) override;

  [[nodiscard]] std::int64_t messages() const { return messages_; }
  [[nodiscard]] std::int64_t rejected_humans() const { return rejected_humans_; }
  [[nodiscard]] std::int64_t rejected_messages() const { return rejected_messages_; }

 private:
  // The message's valid humans into latest_; returns how many were left out, and why (the last).
  std::int64_t accept(const hanav_msgs_msg_dds__TrackedHumans_& msg, const char*& why);

  dds::Participant participant_;
  dds::Reader<hanav_msgs_msg_dds__TrackedHumans_> reader_;
  sources::StampCheck stamps_;
  sources::WriterLock writers_;
  std::string frame_id_;
  std::string instance_;
  double stale_after_s_ = 0.5;
  double max_speed_ = 5.0;
  double max_radius_ = 2.0;
  std::int64_t max_humans_ = 256;
  std::vector<HumanTrack> latest_;
  double received_at_ = 0.0;
  bool received_ = false;
  std::int64_t messages_ = 0;
  std::int64_t rejected_humans_ = 0;
  std::int64_t rejected_messages_ = 0;
};

}  // namespace hanav::plugins

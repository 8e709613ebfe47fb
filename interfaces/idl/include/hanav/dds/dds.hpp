// A small C++ layer over Cyclone DDS's C API (Cyclone 0.10.2 from Debian ships no C++ binding;
// ecosystem.md §3.3): owning handles for participants, topics, readers and writers, QoS with ROS 2's
// defaults, typed write and take, and the loopback-only configuration every hanav process and test
// uses by default (configs/dds/loopback.xml; ecosystem.md §3.4).
//
// What it is for: the DDS plugins (dds_publisher, dds_* sources, pepper) and tools/fake_pepper.
// Errors are Status values (no exceptions); entities are deleted when their owner goes.
//
// Example:
//   hanav::dds::Participant participant;
//   if (Status s = participant.open(42); !s) return s;          // domain 42, loopback only
//   hanav::dds::Writer<geometry_msgs_msg_dds__Twist_> writer;
//   if (Status s = writer.open(participant, "rt/cmd_vel", hanav::dds::QosProfile{}); !s) return s;
//   geometry_msgs_msg_dds__Twist_ twist{};
//   twist.linear_.x_ = 0.3;
//   writer.write(twist);
#pragma once

#include <dds/dds.h>

#include <cstdint>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

#include "hanav/dds/messages.hpp"
#include "hanav/status.hpp"

namespace hanav::dds {

// configs/dds/loopback.xml without its comment (a test checks they agree).
inline constexpr std::string_view kLoopbackConfig =
    "<CycloneDDS><Domain Id=\"any\">"
    "<General><Interfaces><NetworkInterface name=\"lo\"/></Interfaces>"
    "<AllowMulticast>false</AllowMulticast></General>"
    "<Discovery><ParticipantIndex>auto</ParticipantIndex>"
    "<MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>"
    "<Peers><Peer Address=\"localhost\"/></Peers></Discovery>"
    "</Domain></CycloneDDS>";

// The largest domain id Cyclone accepts (ports 7400 + 250 · domain must stay below 65536).
inline constexpr std::uint32_t kMaxDomainId = 230;

// "what: <Cyclone's text for rc>".
[[nodiscard]] Status dds_error(std::string_view what, dds_return_t rc);

// An owned Cyclone entity handle (deleted with its children).
class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }
  ~Entity() { reset(); }

  void reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }
  [[nodiscard]] dds_entity_t handle() const { return handle_; }
  [[nodiscard]] bool is_open() const { return handle_ > 0; }

 private:
  dds_entity_t handle_ = 0;
};

// A domain participant. `config` is Cyclone XML text, a file path or a file:// URI; it must have a
// <Domain Id="any"> or <Domain Id="<domain_id>"> (else Cyclone would quietly use its defaults: every
// interface, multicast). The first participant of a domain id in this process sets the domain's
// configuration; later ones on the same id share it, whatever `config` they pass.
class Participant {
 public:
  Status open(std::uint32_t domain_id, std::string_view config = kLoopbackConfig);
  [[nodiscard]] dds_entity_t handle() const { return entity_.handle(); }
  [[nodiscard]] std::uint32_t domain_id() const { return domain_id_; }
  [[nodiscard]] bool is_open() const { return entity_.is_open(); }

 private:
  Entity entity_;
  std::uint32_t domain_id_ = 0;
};

// Reliability, history and durability of a topic's readers and writers. The default is ROS 2's
// rmw_qos_profile_default (RELIABLE, KEEP_LAST 10, VOLATILE); `sensor_data()` its sensor profile;
// costmaps and maps use transient_local, as Nav2 (ecosystem.md §4.6).
struct QosProfile {
  bool reliable = true;
  std::int32_t depth = 10;
  bool transient_local = false;

  [[nodiscard]] static QosProfile sensor_data() { return {false, 5, false}; }
  [[nodiscard]] static QosProfile latched() { return {true, 1, true}; }
};

namespace detail {
// A topic of `descriptor` and a reader or writer on it; `reader` picks which.
Status open_endpoint(const Participant& participant, const dds_topic_descriptor_t* descriptor, std::string_view topic,
                     const QosProfile& qos, bool reader, Entity& topic_out, Entity& endpoint_out);
}  // namespace detail

// Writes samples of the idlc-generated C type T (messages.hpp lists them).
template <class T>
class Writer {
 public:
  Status open(const Participant& participant, std::string_view topic, const QosProfile& qos = {}) {
    return detail::open_endpoint(participant, MessageType<T>::descriptor(), topic, qos, false, topic_, writer_);
  }
  // Serialises now; `sample` may point at the caller's memory (strings, sequence buffers).
  Status write(const T& sample) {
    if (!writer_.is_open()) return {StatusCode::kFailedPrecondition, "dds writer: not open"};
    const dds_return_t rc = dds_write(writer_.handle(), &sample);
    return rc < 0 ? dds_error("dds_write", rc) : Status::ok();
  }
  // Readers matched now (DDS_PUBLICATION_MATCHED_STATUS current_count); negative on error.
  [[nodiscard]] int matched_readers() const {
    dds_publication_matched_status_t status{};
    return dds_get_publication_matched_status(writer_.handle(), &status) < 0 ? -1
                                                                               : static_cast<int>(status.current_count);
  }
  [[nodiscard]] bool is_open() const { return writer_.is_open(); }

 private:
  Entity topic_;
  Entity writer_;
};

// Takes samples of T. `take(f)` calls f(const T&) - or f(const T&, const dds_sample_info_t&) - for
// every valid sample waiting (at most `max_samples` per call) and returns how many, or a negative
// Cyclone return code.
template <class T>
class Reader {
 public:
  static constexpr int kMaxBatch = 32;

  Status open(const Participant& participant, std::string_view topic, const QosProfile& qos = {}) {
    return detail::open_endpoint(participant, MessageType<T>::descriptor(), topic, qos, true, topic_, reader_);
  }
  template <class F>
  int take(F&& f, int max_samples = kMaxBatch) {
    int taken = 0;
    return take_batch(f, max_samples, taken);
  }
  // Takes every sample waiting, oldest first (take() hands out at most kMaxBatch at a time; a batch
  // of only invalid samples - a writer's dispose or unregister - does not end it).
  template <class F>
  void take_all(F&& f) {
    int taken = 0;
    while (take_batch(f, kMaxBatch, taken) >= 0 && taken >= kMaxBatch) {
    }
  }
  // Writers matched now; negative on error.
  [[nodiscard]] int matched_writers() const {
    dds_subscription_matched_status_t status{};
    return dds_get_subscription_matched_status(reader_.handle(), &status) < 0 ? -1
                                                                                : static_cast<int>(status.current_count);
  }
  [[nodiscard]] bool is_open() const { return reader_.is_open(); }

 private:
  // take(), also saying in `taken` how many samples, valid or not, were taken.
  template <class F>
  int take_batch(F& f, int max_samples, int& taken_out) {
    taken_out = 0;
    if (!reader_.is_open()) return DDS_RETCODE_PRECONDITION_NOT_MET;
    void* samples[kMaxBatch] = {};
    dds_sample_info_t infos[kMaxBatch];
    const int n = max_samples < 1 ? 1 : (max_samples > kMaxBatch ? kMaxBatch : max_samples);
    const dds_return_t taken = dds_take(reader_.handle(), samples, infos, static_cast<size_t>(n), static_cast<uint32_t>(n));
    if (taken < 0) return taken;
    int valid = 0;
    for (dds_return_t i = 0; i < taken; ++i) {
      if (!infos[i].valid_data) continue;
      if constexpr (std::is_invocable_v<F&, const T&, const dds_sample_info_t&>) {
        f(*static_cast<const T*>(samples[i]), infos[i]);  // with the sample's info (publication_handle: its writer)
      } else {
        f(*static_cast<const T*>(samples[i]));
      }
      ++valid;
    }
    dds_return_loan(reader_.handle(), samples, taken);
    taken_out = static_cast<int>(taken);
    return valid;
  }

  Entity topic_;
  Entity reader_;
};

}  // namespace hanav::dds

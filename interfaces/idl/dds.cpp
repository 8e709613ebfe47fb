#include "hanav/dds/dds.hpp"

#include <mutex>
#include <set>
#include <string>

namespace hanav::dds {

Status dds_error(std::string_view what, dds_return_t rc) {
  return Status::internal(std::string(what) + ": " + dds_strretcode(rc < 0 ? -rc : rc));
}

namespace {
// Domains created by this process. Cyclone deletes every participant of a domain with the domain
// entity, so these live until dds_delete(DDS_CYCLONEDDS_HANDLE) at exit.
std::mutex g_domains_mutex;
std::set<std::uint32_t>& created_domains() {
  static std::set<std::uint32_t> domains;
  return domains;
}
}  // namespace

Status Participant::open(std::uint32_t domain_id, std::string_view config) {
  if (domain_id > kMaxDomainId) {
    return Status::invalid("dds: domain id " + std::to_string(domain_id) + " is out of range 0.." +
                           std::to_string(kMaxDomainId));
  }
  {
    const std::lock_guard<std::mutex> lock(g_domains_mutex);
    if (!created_domains().contains(domain_id)) {
      const std::string text(config);
      const dds_entity_t domain = dds_create_domain(domain_id, text.c_str());
      // PRECONDITION_NOT_MET: the domain exists already (created outside this helper); share it.
      if (domain < 0 && domain != DDS_RETCODE_PRECONDITION_NOT_MET) {
        return dds_error("dds: Cyclone refused the configuration of domain " + std::to_string(domain_id) +
                             " (its own message is on standard error); dds_create_domain",
                         domain);
      }
      created_domains().insert(domain_id);
    }
  }
  const dds_entity_t participant = dds_create_participant(domain_id, nullptr, nullptr);
  if (participant < 0) return dds_error("dds_create_participant", participant);
  entity_ = Entity(participant);
  domain_id_ = domain_id;
  return Status::ok();
}

namespace detail {

Status open_endpoint(const Participant& participant, const dds_topic_descriptor_t* descriptor, std::string_view topic,
                     const QosProfile& qos, bool reader, Entity& topic_out, Entity& endpoint_out) {
  if (!participant.is_open()) return {StatusCode::kFailedPrecondition, "dds: the participant is not open"};
  if (topic.empty()) return Status::invalid("dds: empty topic name");
  if (qos.depth < 1) return Status::invalid("dds: history depth must be >= 1");
  const std::string name(topic);
  const dds_entity_t t = dds_create_topic(participant.handle(), descriptor, name.c_str(), nullptr, nullptr);
  if (t < 0) return dds_error("dds_create_topic '" + name + "'", t);
  Entity topic_entity(t);
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, qos.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, DDS_MSECS(100));
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, qos.depth);
  dds_qset_durability(q, qos.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  // As rmw_cyclonedds: a writer that goes away does not dispose its (keyless) instance.
  if (!reader) dds_qset_writer_data_lifecycle(q, false);
  const dds_entity_t e = reader ? dds_create_reader(participant.handle(), t, q, nullptr)
                                : dds_create_writer(participant.handle(), t, q, nullptr);
  dds_delete_qos(q);
  if (e < 0) return dds_error(std::string(reader ? "dds_create_reader '" : "dds_create_writer '") + name + "'", e);
  topic_out = std::move(topic_entity);
  endpoint_out = Entity(e);
  return Status::ok();
}

}  // namespace detail
}  // namespace hanav::dds

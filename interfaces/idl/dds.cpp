#include "hanav/dds/dds.hpp"

#include <dlfcn.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

namespace hanav::dds {

Status dds_error(std::string_view what, dds_return_t rc) {
  return Status::internal(std::string(what) + ": " + dds_strretcode(rc < 0 ? -rc : rc));
}

namespace {
// True when every <Domain Id="..."> of `xml` is "any" or `domain_id`, and there is one: Cyclone
// ignores a Domain element for another id and then uses its own defaults (every interface,
// multicast), which hanav never does silently.
bool domains_match(const std::string& xml, std::uint32_t domain_id) {
  const std::regex element(R"(<\s*Domain\b[^>]*>)", std::regex::icase);
  const std::regex id(R"(\bId\s*=\s*["']([^"']*)["'])", std::regex::icase);
  int domains = 0;
  for (auto it = std::sregex_iterator(xml.begin(), xml.end(), element); it != std::sregex_iterator(); ++it) {
    ++domains;
    std::smatch m;
    const std::string tag = it->str();
    if (!std::regex_search(tag, m, id)) return false;  // Cyclone's default Id is "any"; be explicit
    const std::string v = m[1].str();
    if (v != "any" && v != std::to_string(domain_id)) return false;
  }
  return domains > 0;
}

// The configuration as XML text: a file:// URI or a path is read here, so that it can be checked.
Status config_text(std::string_view config, std::string& out) {
  std::string c(config);
  const bool xml = c.find('<') != std::string::npos;
  if (xml) {
    out = std::move(c);
    return Status::ok();
  }
  if (c.rfind("file://", 0) == 0) c = c.substr(7);
  std::ifstream in(c);
  if (!in) return Status::not_found("dds: cannot read the configuration file '" + c + "'");
  std::stringstream text;
  text << in.rdbuf();
  out = text.str();
  return Status::ok();
}
}  // namespace

namespace {
// Cyclone's threads (receive, lease, garbage collection: one set per domain, and the domains live
// until the process ends) run code of libddsc. libddsc is loaded with the first DDS plugin; when
// the host unloads the last one (`hanav live` shutting down, a registry going away), dlclose would
// unmap libddsc under those threads and the process would crash on its way out. So the library is
// pinned for the life of the process (RTLD_NODELETE on the already loaded libddsc).
void pin_cyclone() {
  static const bool pinned = [] {
    Dl_info info{};
    if (dladdr(reinterpret_cast<void*>(&dds_create_participant), &info) == 0 || info.dli_fname == nullptr) return false;
    return dlopen(info.dli_fname, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE) != nullptr;
  }();
  (void)pinned;
}
}  // namespace

Status Participant::open(std::uint32_t domain_id, std::string_view config) {
  pin_cyclone();
  if (domain_id > kMaxDomainId) {
    return Status::invalid("dds: domain id " + std::to_string(domain_id) + " is out of range 0.." +
                           std::to_string(kMaxDomainId));
  }
  std::string xml;
  if (Status s = config_text(config, xml); !s) return s;
  if (!domains_match(xml, domain_id)) {
    return Status::invalid("dds: the configuration has no <Domain Id=\"any\"> or <Domain Id=\"" +
                           std::to_string(domain_id) + "\">, or one for another domain (Cyclone would then use its "
                           "defaults: every interface, multicast)");
  }
  // The domain entity lives until the process ends (deleting it deletes its participants). When the
  // domain exists already (another hanav DDS plugin of this process opened it), it is shared, with
  // the configuration it was opened with.
  const dds_entity_t domain = dds_create_domain(domain_id, xml.c_str());
  if (domain < 0 && domain != DDS_RETCODE_PRECONDITION_NOT_MET) {
    return dds_error("dds: Cyclone refused the configuration of domain " + std::to_string(domain_id) +
                         " (its own message is on standard error); dds_create_domain",
                     domain);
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
  // max_blocking_time 0: a writer whose history of unacknowledged samples is full refuses the sample
  // at once (the write fails and is counted) instead of waiting: a control cycle never blocks here.
  dds_qset_reliability(q, qos.reliable ? DDS_RELIABILITY_RELIABLE : DDS_RELIABILITY_BEST_EFFORT, 0);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, qos.depth);
  dds_qset_durability(q, qos.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
  // As rmw_cyclonedds: a writer that goes away does not dispose its (keyless) instance.
  if (!reader) dds_qset_writer_data_lifecycle(q, false);
  const dds_entity_t e = reader ? dds_create_reader(participant.handle(), t, q, nullptr)
                                : dds_create_writer(participant.handle(), t, q, nullptr);
  dds_delete_qos(q);
  if (e < 0) return dds_error(std::string(reader ? "dds_create_reader '" : "dds_create_writer '") + name + "'", e);
  endpoint_out = Entity(e);  // the old endpoint goes before its topic
  topic_out = std::move(topic_entity);
  return Status::ok();
}

}  // namespace detail
}  // namespace hanav::dds

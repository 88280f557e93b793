#include "onboard/team/dds_team_link.hpp"

#include <dds/dds.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>
#include <random>
#include <sstream>

#include "onboard/team/dds_message_mapping.hpp"

namespace dvlc::onboard {

namespace {

size_t idx(TeamTopic t) { return static_cast<size_t>(t); }

// Explicitly created domains are shared by every link of the process on that
// domain id (deleting a domain deletes all its participants): refcounted.
struct DomainRegistry {
  std::mutex mutex;
  std::map<int, std::pair<dds_entity_t, int>> domains;
};
DomainRegistry& registry() {
  static DomainRegistry r;
  return r;
}

// A path becomes a file:// URI; URIs, XML and lists pass as they are.
bool resolve_config(const std::string& in, std::string* out, std::string* error) {
  if (in.empty() || in.find('<') != std::string::npos || in.rfind("file://", 0) == 0 ||
      in.find(',') != std::string::npos) {
    *out = in;
    return true;
  }
  std::error_code ec;
  if (!std::filesystem::is_regular_file(in, ec)) {
    if (error) *error = "Cyclone DDS config '" + in + "' is not a file (give a path, file:// URI or inline XML)";
    return false;
  }
  *out = "file://" + std::filesystem::absolute(in, ec).string();
  return true;
}

std::string dds_error(const std::string& what, dds_return_t rc) {
  return what + " failed: " + dds_strretcode(rc);
}

}  // namespace

uint32_t sample_wire_size(const TeamMessage& m) {
  OutgoingSample s;
  if (!to_sample(m, {}, s).empty()) return 0;
  return serialized_size(s.topic(), s.data());
}

const char* to_string(TeammateEvent::Kind k) {
  switch (k) {
    case TeammateEvent::Kind::Joined: return "joined";
    case TeammateEvent::Kind::Lost: return "lost";
    case TeammateEvent::Kind::Left: return "left";
  }
  return "?";
}

DdsTeamLink::DdsTeamLink(const DdsTeamLinkConfig& cfg, const hal::Clock& clock)
    : cfg_(cfg), clock_(clock), team_(cfg.team.begin(), cfg.team.end()) {}

std::unique_ptr<DdsTeamLink> DdsTeamLink::open(const DdsTeamLinkConfig& cfg, const hal::Clock& clock,
                                               std::string* error) {
  std::unique_ptr<DdsTeamLink> link(new DdsTeamLink(cfg, clock));
  if (!link->setup(error)) return nullptr;
  return link;
}

bool DdsTeamLink::setup(std::string* error) {
  auto fail = [&](const std::string& msg) {
    if (error) *error = "DDS team link (robot " + std::to_string(cfg_.self_id) + ", domain " +
                        std::to_string(cfg_.domain_id) + "): " + msg;
    return false;
  };
  if (cfg_.domain_id < 0 || cfg_.domain_id > 230) return fail("domain id must be 0..230");
  std::string config;
  if (!resolve_config(cfg_.cyclone_config, &config, error)) return fail(error ? *error : "bad config");
  const auto domain = static_cast<dds_domainid_t>(cfg_.domain_id);
  if (!config.empty()) {
    auto& reg = registry();
    std::lock_guard<std::mutex> lock(reg.mutex);
    auto it = reg.domains.find(cfg_.domain_id);
    if (it != reg.domains.end()) {
      ++it->second.second;
      holds_domain_ = true;
    } else {
      const dds_entity_t d = dds_create_domain(domain, config.c_str());
      if (d > 0) {
        reg.domains[cfg_.domain_id] = {d, 1};
        holds_domain_ = true;
      } else if (d != DDS_RETCODE_PRECONDITION_NOT_MET) {  // exists already: created implicitly elsewhere
        return fail(dds_error("dds_create_domain (check the Cyclone XML: " + cfg_.cyclone_config + ")",
                              d));
      }
    }
  }

  dds_qos_t* pqos = dds_create_qos();
  const std::string pname = "dvlc-robot-" + std::to_string(cfg_.self_id);
  dds_qset_entity_name(pqos, pname.c_str());
  const std::string udata = "dvlc robot=" + std::to_string(cfg_.self_id) + " pid=" + std::to_string(getpid());
  dds_qset_userdata(pqos, udata.data(), udata.size());
  participant_ = dds_create_participant(domain, pqos, nullptr);
  dds_delete_qos(pqos);
  if (participant_ < 0) return fail(dds_error("dds_create_participant (is the network interface up?)", participant_));

  const dds_duration_t lease = cfg_.liveliness_lease.count();
  for (size_t i = 0; i < kTeamTopicCount; ++i) {
    const TeamTopicSpec& q = team_topics()[i];
    topics_[i] = dds_create_topic(participant_, &topic_descriptor(static_cast<TeamTopic>(i)), q.name, nullptr,
                                  nullptr);
    if (topics_[i] < 0) return fail(dds_error(std::string("dds_create_topic ") + q.name, topics_[i]));
    dds_qos_t* qos = dds_create_qos();
    if (q.reliable)
      dds_qset_reliability(qos, DDS_RELIABILITY_RELIABLE, cfg_.max_blocking.count());
    else
      dds_qset_reliability(qos, DDS_RELIABILITY_BEST_EFFORT, 0);
    dds_qset_durability(qos, q.transient_local ? DDS_DURABILITY_TRANSIENT_LOCAL : DDS_DURABILITY_VOLATILE);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, q.writer_depth);
    // Cyclone keeps transient-local history for late joiners at the
    // durability-service depth (default 1), so it must match the writer's.
    if (q.transient_local)
      dds_qset_durability_service(qos, 0, DDS_HISTORY_KEEP_LAST, q.writer_depth, DDS_LENGTH_UNLIMITED,
                                  DDS_LENGTH_UNLIMITED, DDS_LENGTH_UNLIMITED);
    dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, lease);
    // Presence is not auto-disposed: a lost writer then leaves its instance
    // NOT_ALIVE_NO_WRITERS (Lost) while the destructor disposes it (Left).
    dds_qset_writer_data_lifecycle(qos, static_cast<TeamTopic>(i) != TeamTopic::Presence);
    writers_[i] = dds_create_writer(participant_, topics_[i], qos, nullptr);
    dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, q.reader_depth);
    dds_qset_liveliness(qos, DDS_LIVELINESS_AUTOMATIC, DDS_INFINITY);
    dds_qset_ignorelocal(qos, DDS_IGNORELOCAL_PARTICIPANT);
    readers_[i] = dds_create_reader(participant_, topics_[i], qos, nullptr);
    dds_delete_qos(qos);
    if (writers_[i] < 0) return fail(dds_error(std::string("dds_create_writer ") + q.name, writers_[i]));
    if (readers_[i] < 0) return fail(dds_error(std::string("dds_create_reader ") + q.name, readers_[i]));
  }
  // Presence: this incarnation's id, so that a robot restarted before
  // its old writers expired is still reported as Joined again.
  std::random_device rd;
  incarnation_ = (static_cast<uint64_t>(rd()) << 32) ^ rd() ^ static_cast<uint64_t>(clock_.now().count()) ^
                 static_cast<uint64_t>(getpid());
  OutgoingSample presence;
  presence_sample({clock_.now().count(), ++seq_, cfg_.self_id}, incarnation_, presence);
  write_sample(TeamTopic::Presence, presence.data(), "presence");
  return true;
}

DdsTeamLink::~DdsTeamLink() {
  if (writers_[idx(TeamTopic::Presence)] > 0) {
    dvlc_team_PresenceSample p{};
    p.sender = cfg_.self_id;
    dds_dispose(writers_[idx(TeamTopic::Presence)], &p);  // teammates see Left, not Lost
  }
  if (participant_ > 0) dds_delete(participant_);
  if (holds_domain_) {
    auto& reg = registry();
    std::lock_guard<std::mutex> lock(reg.mutex);
    auto it = reg.domains.find(cfg_.domain_id);
    if (it != reg.domains.end() && --it->second.second == 0) {
      dds_delete(it->second.first);
      reg.domains.erase(it);
    }
  }
}

void DdsTeamLink::write_sample(TeamTopic t, const void* sample, const char* kind_name) {
  const dds_return_t rc = dds_write(writers_[idx(t)], sample);
  if (rc < 0) {
    ++stats_.dropped;
    ++dds_stats_.write_errors;
    dds_stats_.last_error = dds_error(std::string("dds_write ") + topic_name(t), rc);
    return;
  }
  const uint64_t bytes = serialized_size(t, sample);
  auto& c = dds_stats_.by_topic[idx(t)];
  ++c.samples_sent;
  c.bytes_sent += bytes;
  if (t == TeamTopic::Presence) return;  // link overhead, not a team message
  ++stats_.sent;
  stats_.bytes_sent += bytes;
  stats_.bytes_sent_by_kind[kind_name] += bytes;
}

void DdsTeamLink::publish(const TeamMessage& msg) {
  OutgoingSample s;
  const std::string err = to_sample(msg, {clock_.now().count(), ++seq_, cfg_.self_id}, s);
  if (!err.empty()) {  // over a limit, or a sealed message that would not arrive intact: not sent
    ++stats_.dropped;
    ++dds_stats_.write_errors;
    dds_stats_.last_error = std::string(message_kind(msg)) + " not sent: " + err;
    return;
  }
  write_sample(s.topic(), s.data(), message_kind(msg));
}

void DdsTeamLink::take_topic(TeamTopic t) {
  const int n_max = std::max(1, cfg_.max_take);
  std::vector<void*> samples(static_cast<size_t>(n_max), nullptr);
  std::vector<dds_sample_info_t> infos(static_cast<size_t>(n_max));
  const dds_entity_t rd = readers_[idx(t)];
  const dds_return_t n = dds_take(rd, samples.data(), infos.data(), samples.size(), static_cast<uint32_t>(n_max));
  if (n < 0) {
    dds_stats_.last_error = dds_error(std::string("dds_take ") + topic_name(t), n);
    return;
  }
  const hal::Time now = clock_.now();
  for (dds_return_t i = 0; i < n; ++i) {
    const SampleHeader h = sample_header(t, samples[i]);
    const dds_sample_info_t& info = infos[i];
    const int sender = h.sender;
    if (sender == cfg_.self_id) {
      ++dds_stats_.own_samples;
      continue;
    }
    if (!team_.empty() && !team_.count(sender)) {
      if (info.valid_data) {
        ++dds_stats_.foreign_senders;
        ++stats_.rejected;
      }
      continue;
    }
    if (t == TeamTopic::Presence) {
      const uint64_t inc = info.valid_data ? presence_incarnation(samples[i]) : 0;
      if (info.valid_data || info.instance_state == DDS_IST_ALIVE) {
        const bool restarted = info.valid_data && incarnations_.count(sender) && incarnations_[sender] != inc;
        if (info.valid_data) incarnations_[sender] = inc;
        if (!alive_.count(sender) || restarted) {
          alive_.insert(sender);
          gone_.erase(sender);
          events_.push_back({TeammateEvent::Kind::Joined, sender, now});
        }
      } else if (alive_.count(sender)) {
        alive_.erase(sender);
        gone_.insert(sender);
        const bool left = info.instance_state == DDS_IST_NOT_ALIVE_DISPOSED;
        events_.push_back({left ? TeammateEvent::Kind::Left : TeammateEvent::Kind::Lost, sender, now});
      }
      if (info.valid_data) {
        auto& c = dds_stats_.by_topic[idx(t)];
        ++c.samples_received;
        c.bytes_received += serialized_size(t, samples[i]);
        dds_stats_.last_heard[sender] = now;
      }
      continue;
    }
    if (!info.valid_data) continue;  // instance state change only; presence tracks health
    const uint32_t wire = serialized_size(t, samples[i]);
    auto& c = dds_stats_.by_topic[idx(t)];
    ++c.samples_received;
    c.bytes_received += wire;
    dds_stats_.bytes_received_by_robot[sender] += wire;
    ++dds_stats_.samples_received_by_robot[sender];
    dds_stats_.last_heard[sender] = now;
    stats_.bytes_received += wire;
    std::string err;
    auto msg = from_sample(t, samples[i], &err);
    if (!msg) {
      ++stats_.rejected;
      ++dds_stats_.decode_errors;
      dds_stats_.last_error = "robot " + std::to_string(sender) + " on " + err;
      continue;
    }
    ++stats_.received;
    inbox_.push_back(Envelope{sender, h.seq, hal::Time(h.sent_ns), wire, std::move(*msg)});
  }
  if (n > 0) dds_return_loan(rd, samples.data(), n);
}

void DdsTeamLink::poll() {
  take_topic(TeamTopic::Presence);
  dds_liveliness_changed_status_t st{};
  if (dds_get_liveliness_changed_status(readers_[idx(TeamTopic::Presence)], &st) == DDS_RETCODE_OK) {
    dds_stats_.liveliness_alive = st.alive_count;
    dds_stats_.liveliness_not_alive = st.not_alive_count;
  }
}

std::optional<Envelope> DdsTeamLink::receive() {
  if (inbox_.empty()) {
    poll();
    for (size_t i = 0; i < kTeamTopicCount; ++i)
      if (static_cast<TeamTopic>(i) != TeamTopic::Presence) take_topic(static_cast<TeamTopic>(i));
  }
  if (inbox_.empty()) return std::nullopt;
  Envelope e = std::move(inbox_.front());
  inbox_.pop_front();
  return e;
}

std::vector<TeammateEvent> DdsTeamLink::take_teammate_events() {
  std::vector<TeammateEvent> out;
  out.swap(events_);
  return out;
}

std::vector<int> DdsTeamLink::live_teammates() const { return {alive_.begin(), alive_.end()}; }
std::vector<int> DdsTeamLink::lost_teammates() const { return {gone_.begin(), gone_.end()}; }

int DdsTeamLink::matched_writers(TeamTopic t) const {
  dds_subscription_matched_status_t st{};
  if (dds_get_subscription_matched_status(readers_[idx(t)], &st) != DDS_RETCODE_OK) return 0;
  return static_cast<int>(st.current_count);
}

int DdsTeamLink::matched_readers(TeamTopic t) const {
  dds_publication_matched_status_t st{};
  if (dds_get_publication_matched_status(writers_[idx(t)], &st) != DDS_RETCODE_OK) return 0;
  return static_cast<int>(st.current_count);
}

std::string DdsTeamLink::status() const {
  std::ostringstream os;
  os << "dds team link robot " << cfg_.self_id << " domain " << cfg_.domain_id << ": sent " << stats_.sent << " ("
     << stats_.bytes_sent << " B) received " << stats_.received << " (" << stats_.bytes_received << " B) rejected "
     << stats_.rejected << " write errors " << dds_stats_.write_errors << "; alive [";
  for (int r : alive_) os << ' ' << r;
  os << " ] lost [";
  for (int r : gone_) os << ' ' << r;
  os << " ]";
  if (!dds_stats_.last_error.empty()) os << "; last error: " << dds_stats_.last_error;
  os << '\n';
  for (size_t i = 0; i < kTeamTopicCount; ++i) {
    const auto& c = dds_stats_.by_topic[i];
    os << "  " << team_topics()[i].name << ": sent " << c.samples_sent << " / " << c.bytes_sent << " B, received "
       << c.samples_received << " / " << c.bytes_received << " B\n";
  }
  return os.str();
}

}  // namespace dvlc::onboard

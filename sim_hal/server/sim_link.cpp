#include "sim_hal/server/sim_link.hpp"

#include <dds/dds.h>
#include <unistd.h>

#include <filesystem>

#include "dvlc_sim.h"

namespace dvlc::sim {

namespace {

constexpr int32_t kDepth = 64;
constexpr int kMaxTake = 64;

std::string topic_down(int robot) { return "dvlc_sim_down_" + std::to_string(robot); }
constexpr const char* kTopicUp = "dvlc_sim_up";

std::string resolve(const std::string& in) {
  if (in.empty() || in.find('<') != std::string::npos || in.rfind("file://", 0) == 0 || in.find(',') != std::string::npos)
    return in;
  std::error_code ec;
  return "file://" + std::filesystem::absolute(in, ec).string();
}

dds_qos_t* link_qos() {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_MSECS(200));
  dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
  dds_qset_history(q, DDS_HISTORY_KEEP_LAST, kDepth);
  return q;
}

}  // namespace

std::unique_ptr<SimLink> SimLink::open_world(const SimLinkConfig& cfg, const std::vector<int>& robots,
                                             std::string* error) {
  std::unique_ptr<SimLink> l(new SimLink());
  if (!l->setup(cfg, true, robots, error)) return nullptr;
  return l;
}

std::unique_ptr<SimLink> SimLink::open_robot(const SimLinkConfig& cfg, int robot, std::string* error) {
  std::unique_ptr<SimLink> l(new SimLink());
  l->self_ = robot;
  if (!l->setup(cfg, false, {robot}, error)) return nullptr;
  return l;
}

bool SimLink::setup(const SimLinkConfig& cfg, bool world, const std::vector<int>& robots, std::string* error) {
  world_ = world;
  auto fail = [&](const std::string& what, dds_return_t rc) {
    if (error)
      *error = "simulator link (domain " + std::to_string(cfg.domain_id) + "): " + what +
               (rc < 0 ? std::string(": ") + dds_strretcode(rc) : std::string());
    return false;
  };
  if (cfg.domain_id < 0 || cfg.domain_id > 230) return fail("domain id must be 0..230", 0);
  const auto dom = static_cast<dds_domainid_t>(cfg.domain_id);
  const std::string xml = resolve(cfg.cyclone_config);
  if (!xml.empty()) {
    domain_ = dds_create_domain(dom, xml.c_str());
    if (domain_ < 0 && domain_ != DDS_RETCODE_PRECONDITION_NOT_MET)
      return fail("dds_create_domain (check the Cyclone XML " + cfg.cyclone_config + ")", domain_);
    if (domain_ < 0) domain_ = 0;
  }
  dds_qos_t* pq = dds_create_qos();
  const std::string name = world ? "dvlc-world" : "dvlcd-sim-" + std::to_string(self_);
  dds_qset_entity_name(pq, name.c_str());
  participant_ = dds_create_participant(dom, pq, nullptr);
  dds_delete_qos(pq);
  if (participant_ < 0) return fail("dds_create_participant", participant_);

  dds_qos_t* q = link_qos();
  auto make_topic = [&](const std::string& n) {
    return dds_create_topic(participant_, &dvlc_simlink_SimPacket_desc, n.c_str(), nullptr, nullptr);
  };
  const dds_entity_t up = make_topic(kTopicUp);
  if (up < 0) return fail("dds_create_topic dvlc_sim_up", up);
  if (world) {
    reader_ = dds_create_reader(participant_, up, q, nullptr);
    for (int r : robots) {
      const dds_entity_t t = make_topic(topic_down(r));
      if (t < 0) return fail("dds_create_topic " + topic_down(r), t);
      const dds_entity_t w = dds_create_writer(participant_, t, q, nullptr);
      if (w < 0) return fail("dds_create_writer " + topic_down(r), w);
      writers_.push_back({r, w});
    }
  } else {
    const dds_entity_t t = make_topic(topic_down(self_));
    if (t < 0) return fail("dds_create_topic " + topic_down(self_), t);
    reader_ = dds_create_reader(participant_, t, q, nullptr);
    const dds_entity_t w = dds_create_writer(participant_, up, q, nullptr);
    if (w < 0) return fail("dds_create_writer dvlc_sim_up", w);
    writers_.push_back({self_, w});
  }
  dds_delete_qos(q);
  if (reader_ < 0) return fail("dds_create_reader", reader_);
  waitset_ = dds_create_waitset(participant_);
  readcond_ = dds_create_readcondition(reader_, DDS_ANY_STATE);
  if (waitset_ < 0 || readcond_ < 0) return fail("waitset", waitset_ < 0 ? waitset_ : readcond_);
  dds_waitset_attach(waitset_, readcond_, 0);
  return true;
}

SimLink::~SimLink() {
  if (participant_ > 0) dds_delete(participant_);
  if (domain_ > 0) dds_delete(domain_);
}

int32_t SimLink::writer_for(int robot) const {
  for (const auto& [r, w] : writers_)
    if (r == robot || !world_) return w;
  return -1;
}

bool SimLink::send(int robot, SimKind kind, hal::Time t, uint64_t seq, const std::vector<uint8_t>& payload) {
  const dds_entity_t w = writer_for(robot);
  if (w <= 0) return false;
  dvlc_simlink_SimPacket p{};
  p.robot = world_ ? robot : self_;
  p.kind = static_cast<uint8_t>(kind);
  p.time_ns = t.count();
  p.seq = seq;
  p.payload._maximum = p.payload._length = static_cast<uint32_t>(payload.size());
  p.payload._buffer = const_cast<uint8_t*>(payload.data());
  p.payload._release = false;
  const dds_return_t rc = dds_write(w, &p);
  if (rc < 0) {
    ++stats_.write_errors;
    stats_.last_error = std::string("dds_write ") + to_string(kind) + ": " + dds_strretcode(rc);
    return false;
  }
  ++stats_.samples_sent;
  stats_.bytes_sent += payload.size() + 32;
  return true;
}

std::vector<SimMessage> SimLink::take() {
  std::vector<SimMessage> out;
  void* samples[kMaxTake] = {};
  dds_sample_info_t infos[kMaxTake];
  for (;;) {
    const dds_return_t n = dds_take(reader_, samples, infos, kMaxTake, kMaxTake);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      const auto* p = static_cast<const dvlc_simlink_SimPacket*>(samples[i]);
      SimMessage m;
      m.robot = p->robot;
      m.kind = static_cast<SimKind>(p->kind);
      m.time = hal::Time(p->time_ns);
      m.seq = p->seq;
      m.payload.assign(p->payload._buffer, p->payload._buffer + p->payload._length);
      ++stats_.samples_received;
      stats_.bytes_received += m.payload.size() + 32;
      out.push_back(std::move(m));
    }
    dds_return_loan(reader_, samples, n);
    if (n < kMaxTake) break;
  }
  return out;
}

bool SimLink::wait(hal::Duration timeout) {
  const dds_return_t n = dds_waitset_wait(waitset_, nullptr, 0, timeout.count());
  return n > 0;
}

int SimLink::matched_writers() const {
  dds_subscription_matched_status_t st{};
  if (dds_get_subscription_matched_status(reader_, &st) != DDS_RETCODE_OK) return 0;
  return static_cast<int>(st.current_count);
}

}  // namespace dvlc::sim

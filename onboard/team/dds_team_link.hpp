#pragma once
// The team link over Cyclone DDS (C API), one participant per robot.
//
// Every message family has a topic of its own; all carry the IDL type
// dvlc::team::Packet (onboard/team/idl/dvlc_team.idl): {sender (key), kind,
// sent_ns, seq, payload = encode_message() bytes}. One instance per sender,
// so history depths below are per robot.
//
// QoS per topic: the table in onboard/team/team_topics.hpp (TeamTopicSpec:
// reliability, durability, writer/reader keep-last depth), one per TeamTopic.
//
// Reliable keep-last means: every sample arrives unless the writer has
// published `depth` newer ones of its own on that topic before the reader
// acknowledged it (far above the event-driven rates: a map delta and a scene
// per exploration step, a few discoveries per minute).
// All writers: liveliness AUTOMATIC with lease `liveliness_lease` (1 s),
// reliable max_blocking_time `max_blocking` (keep-last writers never wait for
// slow readers), autodispose on clean shutdown. Readers ignore their own
// participant's writers (and samples with sender == self are dropped anyway).
//
// Teammate health: each link publishes one presence sample at start. When a
// teammate's writers lose liveliness (process killed, cable cut) or its
// participant lease ends, the presence instance of that robot turns
// NOT_ALIVE_NO_WRITERS -> TeammateEvent::Lost; a clean shutdown disposes it
// -> Left; a restarted robot's new presence (new incarnation) -> Joined, even
// when it came back before its old writers expired. The agent releases the
// lost robot's pending work (accepted assistance, claimed goal) on Lost/Left.
//
// No threads: receive() (or poll()) takes from the readers without blocking,
// from the agent's loop. Byte counts are serialized sample sizes
// (packet_wire_size(payload)), not RTPS/UDP headers or retransmits.
#include <array>
#include <chrono>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "hal/clock.hpp"
#include "onboard/team/team_link.hpp"
#include "onboard/team/team_topics.hpp"

namespace dvlc::onboard {

inline constexpr uint8_t kPresenceKind = 255;
// Serialized Packet size without payload: 4 encapsulation + 28 header bytes;
// Cyclone pads the whole to a multiple of 4.
inline constexpr uint32_t kPacketOverhead = 32;
inline constexpr uint32_t packet_wire_size(size_t payload) {
  return kPacketOverhead + ((static_cast<uint32_t>(payload) + 3u) & ~3u);
}

struct DdsTeamLinkConfig {
  int domain_id = 0;
  int self_id = 0;
  std::vector<int> team;  // every robot id (self included); other senders are rejected; empty = accept all
  // Path of a cyclonedds.xml, a "file://" URI, inline XML ("<CycloneDDS>..."
  // or fragments such as "<General>...</General>"), or a comma-separated list
  // of these (merged in order). Empty: CYCLONEDDS_URI / Cyclone's defaults.
  std::string cyclone_config;
  hal::Duration liveliness_lease = std::chrono::seconds(1);
  hal::Duration max_blocking = std::chrono::milliseconds(20);
  int max_take = 64;  // samples taken per topic and poll
};

struct TeammateEvent {
  enum class Kind { Joined, Lost, Left };
  Kind kind = Kind::Joined;
  int robot = 0;
  hal::Time at{0};  // link clock when the link noticed
};
const char* to_string(TeammateEvent::Kind k);

struct TopicCounters {
  uint64_t samples_sent = 0, bytes_sent = 0, samples_received = 0, bytes_received = 0;
};

struct DdsLinkStats {
  std::array<TopicCounters, kTeamTopicCount> by_topic{};
  std::map<int, uint64_t> bytes_received_by_robot, samples_received_by_robot;
  std::map<int, hal::Time> last_heard;  // link clock of the last sample from each robot
  uint64_t write_errors = 0, decode_errors = 0, foreign_senders = 0, own_samples = 0;
  uint64_t liveliness_alive = 0, liveliness_not_alive = 0;  // presence reader's liveliness-changed status
  std::string last_error;
};

class DdsTeamLink final : public TeamLink {
 public:
  // Creates the participant, topics, writers, readers and publishes this
  // robot's presence. Nothing and `error` set (with what to fix) on failure.
  static std::unique_ptr<DdsTeamLink> open(const DdsTeamLinkConfig& cfg, const hal::Clock& clock,
                                           std::string* error = nullptr);
  ~DdsTeamLink() override;
  DdsTeamLink(const DdsTeamLink&) = delete;
  DdsTeamLink& operator=(const DdsTeamLink&) = delete;

  int self_id() const override { return cfg_.self_id; }
  void publish(const TeamMessage& msg) override;
  // Next teammate message, or nothing; never blocks. Also runs poll().
  std::optional<Envelope> receive() override;
  const LinkStats& stats() const override { return stats_; }

  // Takes presence changes (receive() calls it; call it alone when only
  // health is wanted).
  void poll();
  std::vector<TeammateEvent> take_teammate_events();
  std::vector<int> live_teammates() const;  // seen and alive now
  std::vector<int> lost_teammates() const;  // seen once, lost or left since
  bool is_alive(int robot) const { return alive_.count(robot) > 0; }
  // Teammates' writers currently matched by this link's reader of `t`, and
  // teammates' readers matched by its writer (discovery done both ways).
  int matched_writers(TeamTopic t) const;
  int matched_readers(TeamTopic t) const;

  const DdsLinkStats& dds_stats() const { return dds_stats_; }
  const DdsTeamLinkConfig& config() const { return cfg_; }
  std::string status() const;  // one line per topic plus a summary

 private:
  DdsTeamLink(const DdsTeamLinkConfig& cfg, const hal::Clock& clock);
  bool setup(std::string* error);
  void take_topic(TeamTopic t);
  void write_packet(TeamTopic t, uint8_t kind, const std::vector<uint8_t>& payload, const char* kind_name);

  DdsTeamLinkConfig cfg_;
  const hal::Clock& clock_;
  std::set<int> team_;
  bool holds_domain_ = false;
  int32_t participant_ = 0;
  std::array<int32_t, kTeamTopicCount> topics_{}, writers_{}, readers_{};
  uint64_t seq_ = 0;
  std::deque<Envelope> inbox_;
  uint64_t incarnation_ = 0;
  std::set<int> alive_, gone_;
  std::map<int, uint64_t> incarnations_;  // teammates' presence payloads
  std::vector<TeammateEvent> events_;
  LinkStats stats_;
  DdsLinkStats dds_stats_;
};

}  // namespace dvlc::onboard

#pragma once
// The team link over Cyclone DDS (C API), one participant per robot.
//
// Every message family has a topic of its own, each with a sample type of
// its own (onboard/team/idl/dvlc_team.idl, C by idlc): a header {sent_ns,
// seq, sender (key), auth} and the topic's message as typed IDL fields (a
// union by message kind where the topic carries several). One instance per
// sender, so history depths below are per robot. The conversion is
// onboard/team/dds_message_mapping.hpp; a sample that breaks its limits (a
// string or sequence too long, a kind not of its topic, a bad zlib stream) is
// rejected and counted (decode_errors, stats().rejected), and a message
// that cannot be sent so is dropped and counted (write_errors).
//
// Authenticated messages (SealedMsg, from AuthenticatedTeamLink) travel as
// the typed fields of their inner message with `auth` = the envelope without
// its payload (header and MAC); the receiving link rebuilds the exact
// envelope bytes (header + encode_message() of the typed fields + MAC) and
// hands that SealedMsg up, so the MAC is checked over what the sender sealed.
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
// when it came back before its old writers expired. dvlcd hands Lost/Left to
// Agent::teammate_lost(), which releases the robot's pending work at once (an
// accepted door job is asked for again, its claimed goal is ignored); the
// agent's own silence timer (teammate_silence_s) covers links without this.
//
// No threads: receive() (or poll()) takes from the readers without blocking,
// from the agent's loop. Byte counts are serialized sample sizes, measured by
// Cyclone's own serializer (sample_wire_size), not RTPS/UDP headers or
// retransmits.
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

// A sample's serialized header: 4 encapsulation bytes, sent_ns 8, seq 8,
// sender 4, auth length 4 (then the auth bytes, 61 when sealed, and the message).
inline constexpr uint32_t kSampleHeaderBytes = 28;
// The serialized size of the sample publish(m) writes (XCDR1, its 4-byte
// encapsulation header included, padded to a multiple of 4, as Cyclone's
// serializer writes it; the same size counts at sender and receivers);
// 0 when m cannot be sent (over a limit of dds_message_mapping.hpp).
uint32_t sample_wire_size(const TeamMessage& m);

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
  void write_sample(TeamTopic t, const void* sample, const char* kind_name);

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

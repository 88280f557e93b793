#pragma once
// Authenticated team messages: a decorator over any TeamLink (memory, DDS,
// lossy, ...). publish() seals every message into a SealedMsg whose bytes are
// an auth envelope (onboard/team/auth_envelope.hpp): sender, a per-sender
// sequence number, the sender's timestamp, the encoded message, HMAC-SHA256
// with the fleet key. receive() opens what the inner link delivers and hands
// on only messages that pass, in this order:
//   unsigned      not a SealedMsg (a plain message, e.g. from a forged publisher)
//   malformed     the envelope's layout is wrong, or its payload is not a message
//   bad_mac       forged (wrong key) or tampered (any byte changed)
//   wrong_sender  the sealed sender is not the transport's sender, is not in
//                 the team, or is this robot
//   replayed      sequence not newer than the last accepted one of that sender
//                 and message kind
//   stale         timestamp older than `max_age` (or further ahead than it)
// A rejected message is counted and dropped: it never reaches the agent.
// Over DdsTeamLink a SealedMsg travels as its inner message's typed IDL fields
// plus the envelope's header and MAC; the receiving link rebuilds the
// envelope byte for byte (onboard/team/dds_team_link.hpp), so these checks
// see exactly what the sender sealed.
//
// Sequence numbers: seq = max(previous + 1, clock in microseconds), so they
// keep growing across a restart of the sender. Replay state is kept per
// sender and message kind: the DDS link delivers its topics in any order to
// one another, but each topic (one writer per robot) in order.
//
// The clock must be shared by the fleet: the world clock in simulation; on
// robots a clock synchronised between them (CLOCK_REALTIME under NTP/PTP),
// with `max_age` above the worst skew plus latency. Not dvlcd's per-process
// SteadyClock: its epoch differs between robots.
// Limits: one key for the fleet, so a robot holding it can speak for any
// other (the sender check only stops honest mix-ups). A restarted receiver
// accepts, within `max_age`, messages it had seen before its restart; DDS
// transient-local history older than `max_age` is not accepted by a late
// joiner (raise max_age to the mission budget if late joiners need it).
//
// Wiring (any TeamLink):
//   auto key = read_fleet_key(path);      // refuses group/other-readable files
//   AuthenticatedTeamLink link(dds_link, std::move(key.key), fleet_clock, {..., team});
//   Agent agent(cfg, hal, reasoner, link, sink);
// Loss injection goes outside: LossyTeamLink(auth_link, ...) drops plain
// messages before they are sealed.
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "hal/clock.hpp"
#include "onboard/team/team_link.hpp"

namespace dvlc::onboard {

struct AuthOptions {
  hal::Duration max_age = std::chrono::seconds(30);
  std::vector<int> team;  // robots whose messages are accepted; empty = any robot but this one
};

enum class AuthVerdict { Accepted, Unsigned, Malformed, BadMac, WrongSender, Replayed, Stale };
const char* to_string(AuthVerdict v);

struct AuthStats {
  uint64_t sealed = 0, accepted = 0;
  uint64_t unsigned_messages = 0, malformed = 0, bad_mac = 0, wrong_sender = 0, replayed = 0, stale = 0;
  std::string last_rejection;  // "robot 3 termination: bad MAC" (never the key)
  uint64_t rejected() const { return unsigned_messages + malformed + bad_mac + wrong_sender + replayed + stale; }
};

class AuthenticatedTeamLink final : public TeamLink {
 public:
  // `inner` and `clock` must outlive this wrapper. Throws std::invalid_argument
  // for a key shorter than kFleetKeyMinBytes.
  AuthenticatedTeamLink(TeamLink& inner, std::vector<uint8_t> key, const hal::Clock& clock, AuthOptions opt = {});
  // Reads the key file (read_fleet_key); nothing and `error` set on failure.
  static std::unique_ptr<AuthenticatedTeamLink> open(TeamLink& inner, const std::string& key_file,
                                                     const hal::Clock& clock, AuthOptions opt = {},
                                                     std::string* error = nullptr);
  ~AuthenticatedTeamLink() override;
  AuthenticatedTeamLink(const AuthenticatedTeamLink&) = delete;
  AuthenticatedTeamLink& operator=(const AuthenticatedTeamLink&) = delete;

  int self_id() const override { return inner_.self_id(); }
  void publish(const TeamMessage& msg) override;
  std::optional<Envelope> receive() override;
  // The inner link's stats; `received` counts accepted messages, `rejected`
  // adds the auth rejections, bytes_sent_by_kind is the inner link's bytes
  // by inner message kind.
  const LinkStats& stats() const override;

  // The verdict on one envelope as the inner link delivered it; when Accepted,
  // `out` gets the opened message and the replay state advances.
  AuthVerdict check(const Envelope& in, Envelope* out);
  // The envelope publish() would send next (for tests and tools).
  SealedMsg seal(const TeamMessage& msg);

  const AuthStats& auth_stats() const { return auth_; }
  const AuthOptions& options() const { return opt_; }
  std::string fingerprint() const;  // of the key, safe to log
  std::string status() const;

 private:
  void reject(AuthVerdict v, const Envelope& e);

  TeamLink& inner_;
  std::vector<uint8_t> key_;
  const hal::Clock& clock_;
  AuthOptions opt_;
  uint64_t last_seq_ = 0;
  std::map<std::pair<int, int>, uint64_t> last_accepted_;  // (sender, kind) -> seq
  AuthStats auth_;
  std::map<std::string, uint64_t> bytes_by_kind_;
  mutable LinkStats merged_;
};

}  // namespace dvlc::onboard

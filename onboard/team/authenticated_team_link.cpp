#include "onboard/team/authenticated_team_link.hpp"

#include <openssl/crypto.h>

#include <algorithm>
#include <iterator>
#include <sstream>
#include <stdexcept>

#include "onboard/team/auth_envelope.hpp"
#include "onboard/team/team_codec.hpp"

namespace dvlc::onboard {

namespace {
constexpr size_t kSealedIndex = std::variant_size_v<TeamMessage> - 1;
static_assert(std::is_same_v<std::variant_alternative_t<kSealedIndex, TeamMessage>, SealedMsg>);
}  // namespace

const char* to_string(AuthVerdict v) {
  switch (v) {
    case AuthVerdict::Accepted: return "accepted";
    case AuthVerdict::Unsigned: return "unsigned";
    case AuthVerdict::Malformed: return "malformed";
    case AuthVerdict::BadMac: return "bad MAC";
    case AuthVerdict::WrongSender: return "wrong sender";
    case AuthVerdict::Replayed: return "replayed";
    case AuthVerdict::Stale: return "stale";
  }
  return "?";
}

AuthenticatedTeamLink::AuthenticatedTeamLink(TeamLink& inner, std::vector<uint8_t> key, const hal::Clock& clock,
                                             AuthOptions opt)
    : inner_(inner), key_(std::move(key)), clock_(clock), opt_(std::move(opt)) {
  if (key_.size() < kFleetKeyMinBytes)
    throw std::invalid_argument("fleet key: at least " + std::to_string(kFleetKeyMinBytes) + " bytes needed");
}

std::unique_ptr<AuthenticatedTeamLink> AuthenticatedTeamLink::open(TeamLink& inner, const std::string& key_file,
                                                                   const hal::Clock& clock, AuthOptions opt,
                                                                   std::string* error) {
  auto k = read_fleet_key(key_file);
  if (!k.ok()) {
    if (error) *error = k.error;
    return nullptr;
  }
  return std::make_unique<AuthenticatedTeamLink>(inner, std::move(k.key), clock, std::move(opt));
}

AuthenticatedTeamLink::~AuthenticatedTeamLink() {
  if (!key_.empty()) OPENSSL_cleanse(key_.data(), key_.size());
}

SealedMsg AuthenticatedTeamLink::seal(const TeamMessage& msg) {
  const int64_t now_ns = clock_.now().count();
  last_seq_ = std::max<uint64_t>(last_seq_ + 1, now_ns > 0 ? static_cast<uint64_t>(now_ns / 1000) : 0);
  AuthHeader h;
  h.sender = self_id();
  h.seq = last_seq_;
  h.timestamp_ns = now_ns;
  h.kind = static_cast<uint8_t>(msg.index());
  return SealedMsg{h.kind, seal_envelope(key_, h, encode_message(msg))};
}

void AuthenticatedTeamLink::publish(const TeamMessage& msg) {
  if (msg.index() == kSealedIndex) {  // already sealed: pass on as it is
    inner_.publish(msg);
    return;
  }
  TeamMessage sealed = seal(msg);
  ++auth_.sealed;
  // What the inner link counted for it: its wire size there (a DDS sample:
  // typed fields plus header and MAC; in memory: the encoded SealedMsg).
  const uint64_t before = inner_.stats().bytes_sent;
  inner_.publish(sealed);
  bytes_by_kind_[message_kind(msg)] += inner_.stats().bytes_sent - before;
}

AuthVerdict AuthenticatedTeamLink::check(const Envelope& in, Envelope* out) {
  const auto* s = std::get_if<SealedMsg>(&in.body);
  if (!s) return AuthVerdict::Unsigned;
  EnvelopeError err = EnvelopeError::None;
  auto o = open_envelope(key_, s->bytes, &err);
  if (!o) return err == EnvelopeError::BadMac ? AuthVerdict::BadMac : AuthVerdict::Malformed;
  const AuthHeader& h = o->header;
  if (h.kind != s->kind || h.kind >= kSealedIndex) return AuthVerdict::Malformed;
  if (h.sender != in.sender || h.sender == self_id()) return AuthVerdict::WrongSender;
  if (!opt_.team.empty() && std::find(opt_.team.begin(), opt_.team.end(), h.sender) == opt_.team.end())
    return AuthVerdict::WrongSender;
  const auto key = std::make_pair(static_cast<int>(h.sender), static_cast<int>(h.kind));
  const auto last = last_accepted_.find(key);
  if (last != last_accepted_.end() && h.seq <= last->second) return AuthVerdict::Replayed;
  const int64_t age = clock_.now().count() - h.timestamp_ns;
  const int64_t max_age = opt_.max_age.count();
  if (age > max_age || age < -max_age) return AuthVerdict::Stale;
  auto msg = decode_message(o->payload);
  if (!msg || msg->index() != h.kind) return AuthVerdict::Malformed;
  last_accepted_[key] = h.seq;
  if (out) *out = Envelope{h.sender, h.seq, hal::Time(h.timestamp_ns), in.wire_bytes, std::move(*msg)};
  return AuthVerdict::Accepted;
}

void AuthenticatedTeamLink::reject(AuthVerdict v, const Envelope& e) {
  switch (v) {
    case AuthVerdict::Unsigned: ++auth_.unsigned_messages; break;
    case AuthVerdict::Malformed: ++auth_.malformed; break;
    case AuthVerdict::BadMac: ++auth_.bad_mac; break;
    case AuthVerdict::WrongSender: ++auth_.wrong_sender; break;
    case AuthVerdict::Replayed: ++auth_.replayed; break;
    case AuthVerdict::Stale: ++auth_.stale; break;
    case AuthVerdict::Accepted: return;
  }
  static constexpr const char* kInner[] = {"mission", "proposal", "review", "accepted", "state", "map",
                                           "candidates", "goal", "scene", "discovery", "assist_request",
                                           "assist_accept", "assist_done", "termination"};
  static_assert(std::size(kInner) == kSealedIndex);
  const auto* s = std::get_if<SealedMsg>(&e.body);
  const char* kind = s ? (s->kind < kSealedIndex ? kInner[s->kind] : "sealed ?") : message_kind(e.body);
  auth_.last_rejection = "robot " + std::to_string(e.sender) + " " + kind + ": " + to_string(v);
}

std::optional<Envelope> AuthenticatedTeamLink::receive() {
  while (auto e = inner_.receive()) {
    Envelope out;
    const AuthVerdict v = check(*e, &out);
    if (v == AuthVerdict::Accepted) {
      ++auth_.accepted;
      return out;
    }
    reject(v, *e);
  }
  return std::nullopt;
}

const LinkStats& AuthenticatedTeamLink::stats() const {
  merged_ = inner_.stats();
  merged_.received = auth_.accepted;
  merged_.rejected += auth_.rejected();
  merged_.bytes_sent_by_kind = bytes_by_kind_;
  return merged_;
}

std::string AuthenticatedTeamLink::fingerprint() const { return key_fingerprint(key_); }

std::string AuthenticatedTeamLink::status() const {
  std::ostringstream os;
  os << "authenticated link robot " << self_id() << " (key " << fingerprint() << ", max age "
     << hal::to_seconds(opt_.max_age) << " s): sealed " << auth_.sealed << ", accepted " << auth_.accepted
     << ", rejected " << auth_.rejected() << " (unsigned " << auth_.unsigned_messages << ", malformed "
     << auth_.malformed << ", bad MAC " << auth_.bad_mac << ", wrong sender " << auth_.wrong_sender << ", replayed "
     << auth_.replayed << ", stale " << auth_.stale << ")";
  if (!auth_.last_rejection.empty()) os << "; last: " << auth_.last_rejection;
  return os.str();
}

}  // namespace dvlc::onboard

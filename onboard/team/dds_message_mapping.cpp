#include "onboard/team/dds_message_mapping.hpp"

#include <dds/dds.h>
#include <dds/ddsi/ddsi_cdrstream.h>

#include <algorithm>
#include <cstring>
#include <type_traits>

#include "onboard/team/auth_envelope.hpp"
#include "onboard/team/team_codec.hpp"

namespace dvlc::onboard {

namespace {

// The TeamMessage alternative index of T: the union discriminators and the
// auth envelope's kind byte.
template <class T, class... Ts>
constexpr uint8_t index_in(const std::variant<Ts...>*) {
  constexpr bool same[] = {std::is_same_v<T, Ts>...};
  for (uint8_t i = 0; i < sizeof...(Ts); ++i)
    if (same[i]) return i;
  return 255;
}
template <class T>
constexpr uint8_t kKind = index_in<T>(static_cast<const TeamMessage*>(nullptr));
constexpr uint8_t kSealedKind = kKind<SealedMsg>;

template <class S>
constexpr TeamTopic kTopicOf = [] {
  if constexpr (std::is_same_v<S, dvlc_team_MissionSample>) return TeamTopic::Mission;
  else if constexpr (std::is_same_v<S, dvlc_team_AllocationSample>) return TeamTopic::Allocation;
  else if constexpr (std::is_same_v<S, dvlc_team_AssistanceSample>) return TeamTopic::Assistance;
  else if constexpr (std::is_same_v<S, dvlc_team_GoalSample>) return TeamTopic::Goal;
  else if constexpr (std::is_same_v<S, dvlc_team_StatementSample>) return TeamTopic::Statements;
  else if constexpr (std::is_same_v<S, dvlc_team_MapSample>) return TeamTopic::Map;
  else if constexpr (std::is_same_v<S, dvlc_team_CandidatesSample>) return TeamTopic::Candidates;
  else if constexpr (std::is_same_v<S, dvlc_team_StateSample>) return TeamTopic::State;
  else return TeamTopic::Presence;
}();

// Calls f with the sample of topic t as its C type.
template <class F>
decltype(auto) visit_sample(TeamTopic t, const void* p, F&& f) {
  switch (t) {
    case TeamTopic::Mission: return f(*static_cast<const dvlc_team_MissionSample*>(p));
    case TeamTopic::Allocation: return f(*static_cast<const dvlc_team_AllocationSample*>(p));
    case TeamTopic::Assistance: return f(*static_cast<const dvlc_team_AssistanceSample*>(p));
    case TeamTopic::Goal: return f(*static_cast<const dvlc_team_GoalSample*>(p));
    case TeamTopic::Statements: return f(*static_cast<const dvlc_team_StatementSample*>(p));
    case TeamTopic::Map: return f(*static_cast<const dvlc_team_MapSample*>(p));
    case TeamTopic::Candidates: return f(*static_cast<const dvlc_team_CandidatesSample*>(p));
    case TeamTopic::State: return f(*static_cast<const dvlc_team_StateSample*>(p));
    case TeamTopic::Presence: break;
  }
  return f(*static_cast<const dvlc_team_PresenceSample*>(p));
}

// ---- message -> C sample ------------------------------------------------

dvlc_team_Vec2 c_vec(hal::Vec2 v) { return {v.x, v.y}; }

template <class Seq, class T>
Seq c_seq(T* items, size_t n) {
  Seq s{};
  s._maximum = s._length = static_cast<uint32_t>(n);
  s._buffer = n ? items : nullptr;
  s._release = false;
  return s;
}

// Fills the C fields of one message; the strings point into the message,
// which the OutgoingSample owns. `err` gets the first broken limit.
struct Filler {
  std::vector<char*>& strings;
  std::vector<dvlc_team_CandidateInfo>& candidates;
  std::string err;

  char* str(const std::string& s, const char* what) {
    if (s.size() > kMaxStringBytes && err.empty())
      err = std::string(what) + ": " + std::to_string(s.size()) + " bytes, more than " +
            std::to_string(kMaxStringBytes);
    if (s.find('\0') != std::string::npos && err.empty()) err = std::string(what) + ": holds a NUL byte";
    return const_cast<char*>(s.c_str());  // Cyclone only reads it
  }
  bool count_ok(size_t n, const char* what) {
    if (n <= kMaxSequenceItems) return true;
    if (err.empty())
      err = std::string(what) + ": " + std::to_string(n) + " items, more than " + std::to_string(kMaxSequenceItems);
    return false;
  }
  dds_sequence_string strs(const std::vector<std::string>& v, const char* what) {
    count_ok(v.size(), what);
    strings.clear();
    for (const auto& s : v) strings.push_back(str(s, what));
    return c_seq<dds_sequence_string>(strings.data(), strings.size());
  }

  dvlc_team_MissionMsg operator()(const MissionMsg& m) { return {str(m.instruction, "instruction"), m.leader}; }
  dvlc_team_TerminationMsg operator()(const TerminationMsg& m) { return {str(m.reason, "reason")}; }
  dvlc_team_AllocationProposal operator()(const AllocationProposal& m) {
    return {m.round, str(m.task_assign, "task_assign")};
  }
  dvlc_team_AllocationReview operator()(const AllocationReview& m) {
    return {m.round, m.task_done, str(m.feedback, "feedback")};
  }
  dvlc_team_AllocationAccepted operator()(const AllocationAccepted& m) {
    return {str(m.task_assign, "task_assign"), strs(m.subtasks, "subtasks")};
  }
  dvlc_team_RobotStateMsg operator()(const RobotStateMsg& m) {
    return {{m.pose.x, m.pose.y, m.pose.z, m.pose.yaw}, str(m.mode, "mode"), m.has_goal,
            m.has_goal ? c_vec(m.goal) : dvlc_team_Vec2{0, 0}, m.steps};
  }
  dvlc_team_CandidatesMsg operator()(const CandidatesMsg& m) {
    count_ok(m.candidates.size(), "candidates");
    candidates.clear();
    for (const auto& c : m.candidates) candidates.push_back({c_vec(c.position), c.semantic, str(c.label, "label")});
    return {c_seq<dds_sequence_dvlc_team_CandidateInfo>(candidates.data(), candidates.size())};
  }
  dvlc_team_GoalMsg operator()(const GoalMsg& m) { return {m.active, c_vec(m.goal)}; }
  dvlc_team_SceneMsg operator()(const SceneMsg& m) {
    count_ok(m.photo_bearings.size(), "photo_bearings");
    return {c_vec(m.position), str(m.description, "description"), strs(m.objects, "objects"),
            c_seq<dds_sequence_double>(const_cast<double*>(m.photo_bearings.data()), m.photo_bearings.size())};
  }
  dvlc_team_DiscoveryMsg operator()(const DiscoveryMsg& m) {
    return {str(m.statement, "statement"), str(m.target, "target"), m.is_room, c_vec(m.position)};
  }
  dvlc_team_AssistRequestMsg operator()(const AssistRequestMsg& m) {
    return {m.request_id,         str(m.target, "target"),         c_vec(m.position),
            c_vec(m.approach),    str(m.capability, "capability"), m.preferred_robot};
  }
  dvlc_team_AssistAcceptMsg operator()(const AssistAcceptMsg& m) { return {m.request_id, m.requester}; }
  dvlc_team_AssistDoneMsg operator()(const AssistDoneMsg& m) {
    const bool w = m.has_doorway;
    return {m.request_id, m.requester, m.success, w, w ? c_vec(m.doorway_a) : dvlc_team_Vec2{0, 0},
            w ? c_vec(m.doorway_b) : dvlc_team_Vec2{0, 0}};
  }
};

// ---- C sample -> message -------------------------------------------------

// Booleans as the byte that arrived (a forged 2 is true, never UB).
bool c_bool(const bool& b) {
  uint8_t v = 0;
  std::memcpy(&v, &b, 1);
  return v != 0;
}
hal::Vec2 vec(const dvlc_team_Vec2& v) { return {v.x, v.y}; }

struct Reader {
  std::string err;

  void fail(const std::string& e) {
    if (err.empty()) err = e;
  }
  std::string str(const char* s, const char* what) {
    if (!s) return {};
    const size_t n = strnlen(s, kMaxStringBytes + 1);
    if (n > kMaxStringBytes) {
      fail(std::string(what) + ": longer than " + std::to_string(kMaxStringBytes) + " bytes");
      return {};
    }
    return std::string(s, n);
  }
  template <class Seq>
  bool seq_ok(const Seq& s, size_t max, const char* what) {
    if (s._length > max) {
      fail(std::string(what) + ": " + std::to_string(s._length) + " items, more than " + std::to_string(max));
      return false;
    }
    if (s._length > 0 && !s._buffer) {
      fail(std::string(what) + ": no buffer");
      return false;
    }
    return true;
  }
  std::vector<std::string> strs(const dds_sequence_string& s, const char* what) {
    std::vector<std::string> out;
    if (!seq_ok(s, kMaxSequenceItems, what)) return out;
    out.reserve(s._length);
    for (uint32_t i = 0; i < s._length; ++i) out.push_back(str(s._buffer[i], what));
    return out;
  }

  MissionMsg msg(const dvlc_team_MissionMsg& m) { return {str(m.instruction, "instruction"), m.leader}; }
  TerminationMsg msg(const dvlc_team_TerminationMsg& m) { return {str(m.reason, "reason")}; }
  AllocationProposal msg(const dvlc_team_AllocationProposal& m) { return {m.round, str(m.task_assign, "task_assign")}; }
  AllocationReview msg(const dvlc_team_AllocationReview& m) {
    return {m.round, c_bool(m.task_done), str(m.feedback, "feedback")};
  }
  AllocationAccepted msg(const dvlc_team_AllocationAccepted& m) {
    return {str(m.task_assign, "task_assign"), strs(m.subtasks, "subtasks")};
  }
  RobotStateMsg msg(const dvlc_team_RobotStateMsg& m) {
    RobotStateMsg r;
    r.pose = {m.pose.x, m.pose.y, m.pose.z, m.pose.yaw};
    r.mode = str(m.mode, "mode");
    r.has_goal = c_bool(m.has_goal);
    if (r.has_goal) r.goal = vec(m.goal);
    r.steps = m.steps;
    return r;
  }
  CandidatesMsg msg(const dvlc_team_CandidatesMsg& m) {
    CandidatesMsg r;
    if (!seq_ok(m.candidates, kMaxSequenceItems, "candidates")) return r;
    for (uint32_t i = 0; i < m.candidates._length; ++i) {
      const auto& c = m.candidates._buffer[i];
      r.candidates.push_back({vec(c.position), c_bool(c.semantic), str(c.label, "label")});
    }
    return r;
  }
  GoalMsg msg(const dvlc_team_GoalMsg& m) { return {c_bool(m.active), vec(m.goal)}; }
  SceneMsg msg(const dvlc_team_SceneMsg& m) {
    std::vector<double> bearings;
    if (seq_ok(m.photo_bearings, kMaxSequenceItems, "photo_bearings"))
      bearings.assign(m.photo_bearings._buffer, m.photo_bearings._buffer + m.photo_bearings._length);
    return {vec(m.position), str(m.description, "description"), strs(m.objects, "objects"), std::move(bearings)};
  }
  DiscoveryMsg msg(const dvlc_team_DiscoveryMsg& m) {
    return {str(m.statement, "statement"), str(m.target, "target"), c_bool(m.is_room), vec(m.position)};
  }
  AssistRequestMsg msg(const dvlc_team_AssistRequestMsg& m) {
    return {m.request_id,       str(m.target, "target"),         vec(m.position),
            vec(m.approach),    str(m.capability, "capability"), m.preferred_robot};
  }
  AssistAcceptMsg msg(const dvlc_team_AssistAcceptMsg& m) { return {m.request_id, m.requester}; }
  AssistDoneMsg msg(const dvlc_team_AssistDoneMsg& m) {
    AssistDoneMsg r{m.request_id, m.requester, c_bool(m.success)};
    r.has_doorway = c_bool(m.has_doorway);
    if (r.has_doorway) {
      r.doorway_a = vec(m.doorway_a);
      r.doorway_b = vec(m.doorway_b);
    }
    return r;
  }
  CompressedMapDelta map(const dvlc_team_MapDeltaMsg& m) {
    CompressedMapDelta d{m.first_index, m.cell_count, {}};
    if (seq_ok(m.rle_zlib, kMaxMapDeltaZlibBytes, "map delta zlib bytes"))
      d.zlib.assign(m.rle_zlib._buffer, m.rle_zlib._buffer + m.rle_zlib._length);
    return d;
  }
};

// The union's message, or nothing for a discriminator that is not a case.
std::optional<TeamMessage> body(Reader& r, const dvlc_team_MissionBody& b) {
  if (b._d == kKind<MissionMsg>) return r.msg(b._u.mission);
  if (b._d == kKind<TerminationMsg>) return r.msg(b._u.termination);
  return std::nullopt;
}
std::optional<TeamMessage> body(Reader& r, const dvlc_team_AllocationBody& b) {
  if (b._d == kKind<AllocationProposal>) return r.msg(b._u.proposal);
  if (b._d == kKind<AllocationReview>) return r.msg(b._u.review);
  if (b._d == kKind<AllocationAccepted>) return r.msg(b._u.accepted);
  return std::nullopt;
}
std::optional<TeamMessage> body(Reader& r, const dvlc_team_AssistanceBody& b) {
  if (b._d == kKind<AssistRequestMsg>) return r.msg(b._u.request);
  if (b._d == kKind<AssistAcceptMsg>) return r.msg(b._u.accept);
  if (b._d == kKind<AssistDoneMsg>) return r.msg(b._u.done);
  return std::nullopt;
}
std::optional<TeamMessage> body(Reader& r, const dvlc_team_StatementBody& b) {
  if (b._d == kKind<SceneMsg>) return r.msg(b._u.scene);
  if (b._d == kKind<DiscoveryMsg>) return r.msg(b._u.discovery);
  return std::nullopt;
}

// The envelope a sealed sample stood for: header, payload, MAC.
SealedMsg rebuild(const dds_sequence_octet& auth, uint8_t kind, const std::vector<uint8_t>& payload) {
  SealedMsg s{kind, {}};
  s.bytes.reserve(auth._length + payload.size());
  s.bytes.insert(s.bytes.end(), auth._buffer, auth._buffer + kAuthHeaderSize);
  s.bytes.insert(s.bytes.end(), payload.begin(), payload.end());
  s.bytes.insert(s.bytes.end(), auth._buffer + kAuthHeaderSize, auth._buffer + auth._length);
  return s;
}

template <class S>
std::optional<TeamMessage> read_sample(const S& s, std::string* error) {
  Reader r;
  auto fail = [&](const std::string& e) -> std::optional<TeamMessage> {
    if (error) *error = std::string(topic_name(kTopicOf<S>)) + ": " + e;
    return std::nullopt;
  };
  const bool sealed = s.auth._length > 0;
  if (sealed && (s.auth._length != kAuthOverhead || !s.auth._buffer))
    return fail("auth is " + std::to_string(s.auth._length) + " bytes, not " + std::to_string(kAuthOverhead));
  std::optional<TeamMessage> m;
  if constexpr (std::is_same_v<S, dvlc_team_MapSample>) {
    CompressedMapDelta d = r.map(s.delta);
    if (!r.err.empty()) return fail(r.err);
    if (sealed) return rebuild(s.auth, kKind<MapDeltaMsg>, encode_compressed_map_delta(d));
    auto rle = zlib_decompress(d.zlib, kMaxMapDeltaRleBytes);
    if (!rle) return fail("map delta: bad zlib stream (or more than " + std::to_string(kMaxMapDeltaRleBytes) + " bytes)");
    m = MapDeltaMsg{d.first_index, std::move(*rle), d.cell_count};
  } else if constexpr (std::is_same_v<S, dvlc_team_GoalSample>) {
    m = r.msg(s.goal);
  } else if constexpr (std::is_same_v<S, dvlc_team_CandidatesSample>) {
    m = r.msg(s.candidates);
  } else if constexpr (std::is_same_v<S, dvlc_team_StateSample>) {
    m = r.msg(s.state);
  } else if constexpr (std::is_same_v<S, dvlc_team_PresenceSample>) {
    return fail("presence carries no message");
  } else {
    m = body(r, s.body);
    if (!m) return fail("kind " + std::to_string(s.body._d) + " is not one of this topic's");
  }
  if (!r.err.empty()) return fail(r.err);
  if (!sealed) return m;
  return rebuild(s.auth, static_cast<uint8_t>(m->index()), encode_message(*m));
}

template <class S>
void put_header(S& s, const SampleHeader& h, std::vector<uint8_t>& auth) {
  s.sent_ns = h.sent_ns;
  s.seq = h.seq;
  s.sender = h.sender;
  s.auth = c_seq<dds_sequence_octet>(auth.data(), auth.size());
}

}  // namespace

template <class S>
S& OutgoingSample::emplace(const SampleHeader& h) {
  topic_ = kTopicOf<S>;
  S& s = sample_.emplace<S>();
  put_header(s, h, auth_);
  return s;
}

const void* OutgoingSample::data() const {
  return std::visit([](const auto& s) -> const void* { return &s; }, sample_);
}

std::string to_sample(const TeamMessage& m, const SampleHeader& h, OutgoingSample& out) {
  out.auth_.clear();
  const auto* sealed = std::get_if<SealedMsg>(&m);
  std::optional<CompressedMapDelta> sealed_map;
  if (sealed) {
    // The envelope's inner message, typed; the envelope minus payload in auth.
    EnvelopeError e = EnvelopeError::None;
    auto o = parse_envelope(sealed->bytes, &e);
    if (!o) return std::string("sealed message: ") + to_string(e);
    if (o->header.kind != sealed->kind || sealed->kind >= kSealedKind)
      return "sealed message: kind " + std::to_string(sealed->kind) + " does not match its envelope's";
    std::string err;
    if (sealed->kind == kKind<MapDeltaMsg>) {
      sealed_map = decode_compressed_map_delta(o->payload, &err);
      if (!sealed_map) return "sealed map delta: " + err;
      out.msg_ = MapDeltaMsg{};
    } else {
      auto inner = decode_message(o->payload, &err);
      if (!inner) return "sealed message: payload: " + err;
      if (inner->index() != sealed->kind) return "sealed message: payload kind does not match";
      out.msg_ = std::move(*inner);
    }
    out.auth_.assign(sealed->bytes.begin(), sealed->bytes.begin() + kAuthHeaderSize);
    out.auth_.insert(out.auth_.end(), sealed->bytes.end() - kAuthMacSize, sealed->bytes.end());
  } else {
    out.msg_ = m;
  }

  Filler f{out.strings_, out.candidates_, {}};
  const TeamMessage& msg = out.msg_;
  const uint8_t kind = static_cast<uint8_t>(msg.index());
  switch (kind) {
#define DVLC_UNION_CASE(Msg, Sample, member)            \
  case kKind<Msg>: {                                    \
    auto& s = out.emplace<Sample>(h);                   \
    s.body._d = kind;                                   \
    s.body._u.member = f(std::get<Msg>(msg));           \
    break;                                              \
  }
    DVLC_UNION_CASE(MissionMsg, dvlc_team_MissionSample, mission)
    DVLC_UNION_CASE(TerminationMsg, dvlc_team_MissionSample, termination)
    DVLC_UNION_CASE(AllocationProposal, dvlc_team_AllocationSample, proposal)
    DVLC_UNION_CASE(AllocationReview, dvlc_team_AllocationSample, review)
    DVLC_UNION_CASE(AllocationAccepted, dvlc_team_AllocationSample, accepted)
    DVLC_UNION_CASE(AssistRequestMsg, dvlc_team_AssistanceSample, request)
    DVLC_UNION_CASE(AssistAcceptMsg, dvlc_team_AssistanceSample, accept)
    DVLC_UNION_CASE(AssistDoneMsg, dvlc_team_AssistanceSample, done)
    DVLC_UNION_CASE(SceneMsg, dvlc_team_StatementSample, scene)
    DVLC_UNION_CASE(DiscoveryMsg, dvlc_team_StatementSample, discovery)
#undef DVLC_UNION_CASE
    case kKind<GoalMsg>: out.emplace<dvlc_team_GoalSample>(h).goal = f(std::get<GoalMsg>(msg)); break;
    case kKind<CandidatesMsg>:
      out.emplace<dvlc_team_CandidatesSample>(h).candidates = f(std::get<CandidatesMsg>(msg));
      break;
    case kKind<RobotStateMsg>: out.emplace<dvlc_team_StateSample>(h).state = f(std::get<RobotStateMsg>(msg)); break;
    case kKind<MapDeltaMsg>: {
      auto& s = out.emplace<dvlc_team_MapSample>(h);
      CompressedMapDelta d;
      if (sealed_map) {
        d = std::move(*sealed_map);
      } else {
        const auto& md = std::get<MapDeltaMsg>(msg);
        if (md.rle.size() > kMaxMapDeltaRleBytes)
          return "map delta: " + std::to_string(md.rle.size()) + " rle bytes, more than " +
                 std::to_string(kMaxMapDeltaRleBytes);
        d = {md.first_index, md.cell_count, zlib_compress(md.rle)};
        if (d.zlib.empty()) return "map delta: zlib failed";
      }
      if (d.zlib.size() > kMaxMapDeltaZlibBytes) return "map delta: zlib bytes over the limit";
      out.zlib_ = std::move(d.zlib);
      s.delta = {d.first_index, d.cell_count, c_seq<dds_sequence_octet>(out.zlib_.data(), out.zlib_.size())};
      break;
    }
    default: return "a sealed message inside a sealed message";
  }
  if (!f.err.empty()) return f.err;
  if (sealed) {
    // What the receiver will rebuild must be the envelope itself, or its MAC fails there.
    std::string err;
    auto back = from_sample(out.topic_, out.data(), &err);
    const auto* s = back ? std::get_if<SealedMsg>(&*back) : nullptr;
    if (!s) return "sealed message: " + err;
    if (s->bytes != sealed->bytes) return "sealed message: its payload does not re-encode to itself";
  }
  return "";
}

std::string presence_sample(const SampleHeader& h, uint64_t incarnation, OutgoingSample& out) {
  out.auth_.clear();
  out.emplace<dvlc_team_PresenceSample>(h).incarnation = incarnation;
  return "";
}

SampleHeader sample_header(TeamTopic t, const void* sample) {
  return visit_sample(t, sample, [](const auto& s) { return SampleHeader{s.sent_ns, s.seq, s.sender}; });
}

uint64_t presence_incarnation(const void* presence_sample) {
  return static_cast<const dvlc_team_PresenceSample*>(presence_sample)->incarnation;
}

std::optional<TeamMessage> from_sample(TeamTopic t, const void* sample, std::string* error) {
  return visit_sample(t, sample, [&](const auto& s) { return read_sample(s, error); });
}

const dds_topic_descriptor_t& topic_descriptor(TeamTopic t) {
  switch (t) {
    case TeamTopic::Mission: return dvlc_team_MissionSample_desc;
    case TeamTopic::Allocation: return dvlc_team_AllocationSample_desc;
    case TeamTopic::Assistance: return dvlc_team_AssistanceSample_desc;
    case TeamTopic::Goal: return dvlc_team_GoalSample_desc;
    case TeamTopic::Statements: return dvlc_team_StatementSample_desc;
    case TeamTopic::Map: return dvlc_team_MapSample_desc;
    case TeamTopic::Candidates: return dvlc_team_CandidatesSample_desc;
    case TeamTopic::State: return dvlc_team_StateSample_desc;
    case TeamTopic::Presence: break;
  }
  return dvlc_team_PresenceSample_desc;
}

uint32_t serialized_size(TeamTopic t, const void* sample) {
  dds_ostream_t os;
  dds_ostream_init(&os, 0, CDR_ENC_VERSION_1);
  dds_stream_write(&os, static_cast<const char*>(sample), topic_descriptor(t).m_ops);
  const uint32_t n = os.m_index;
  dds_ostream_fini(&os);
  return 4 + ((n + 3u) & ~3u);
}

}  // namespace dvlc::onboard

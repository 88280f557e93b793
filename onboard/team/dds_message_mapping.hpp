#pragma once
// Team messages <-> the C samples of the IDL types (onboard/team/idl/dvlc_team.idl,
// C by idlc). Pure: no DDS entities, no I/O; the DDS link writes and takes
// what these functions fill and read. Private to the team library (the C
// types show nowhere else).
//
// A plain message travels as its typed fields with `auth` empty. A SealedMsg
// (onboard/team/authenticated_team_link.hpp) travels as the typed fields of
// its inner message with `auth` = the envelope without its payload (29 header
// bytes, 32 MAC bytes); the receiver rebuilds the envelope byte for byte,
// header + encode_message(typed fields) + MAC, so the MAC is checked over
// exactly the bytes the sender sealed. The sender checks that rebuilding
// gives its envelope back before it writes (encode_message is canonical:
// deterministic, and equal after a decode; map deltas keep their zlib bytes).
//
// Limits (a received sample over one is rejected; a message over one is not
// sent): each string kMaxStringBytes and free of NUL bytes, each sequence
// kMaxSequenceItems, a map delta's zlib bytes kMaxMapDeltaZlibBytes and its
// inflated rle the codec's 8 MiB, auth empty or exactly kAuthOverhead.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "dvlc_team.h"
#include "onboard/team/messages.hpp"
#include "onboard/team/team_topics.hpp"

namespace dvlc::onboard {

inline constexpr size_t kMaxStringBytes = 64u << 10;
inline constexpr size_t kMaxSequenceItems = 4096;
inline constexpr size_t kMaxMapDeltaRleBytes = 8u << 20;            // as team_codec inflates at most
inline constexpr size_t kMaxMapDeltaZlibBytes = (8u << 20) + (8u << 10);  // above zlib's bound for that

struct SampleHeader {
  int64_t sent_ns = 0;
  uint64_t seq = 0;
  int32_t sender = 0;
};

// One sample to write: the C struct of its topic and the storage its pointers
// refer to (strings and buffers of a copy of the message). Not copyable or
// movable: it points into itself.
class OutgoingSample {
 public:
  OutgoingSample() = default;
  OutgoingSample(const OutgoingSample&) = delete;
  OutgoingSample& operator=(const OutgoingSample&) = delete;

  TeamTopic topic() const { return topic_; }
  const void* data() const;  // the dvlc_team_<...>Sample of topic()

 private:
  friend std::string to_sample(const TeamMessage&, const SampleHeader&, OutgoingSample&);
  friend std::string presence_sample(const SampleHeader&, uint64_t, OutgoingSample&);
  template <class S>
  S& emplace(const SampleHeader& h);

  TeamTopic topic_ = TeamTopic::Presence;
  TeamMessage msg_;  // what the strings point into
  std::vector<uint8_t> zlib_, auth_;
  std::vector<char*> strings_;
  std::vector<dvlc_team_CandidateInfo> candidates_;
  std::variant<dvlc_team_PresenceSample, dvlc_team_MissionSample, dvlc_team_AllocationSample,
               dvlc_team_AssistanceSample, dvlc_team_GoalSample, dvlc_team_StatementSample, dvlc_team_MapSample,
               dvlc_team_CandidatesSample, dvlc_team_StateSample>
      sample_;
};

// Fills `out` with the sample of `m` (on topic_of(m)); "" when done, else
// what is wrong (a string with a NUL byte or over a limit, a SealedMsg that
// is no envelope or whose payload does not re-encode to itself).
std::string to_sample(const TeamMessage& m, const SampleHeader& h, OutgoingSample& out);
// The presence sample: this link's incarnation.
std::string presence_sample(const SampleHeader& h, uint64_t incarnation, OutgoingSample& out);

// Reading a received sample of topic `t` (a dvlc_team_<...>Sample as Cyclone
// delivered it). The header is there for any sample, also key-only ones.
SampleHeader sample_header(TeamTopic t, const void* sample);
uint64_t presence_incarnation(const void* presence_sample);
// The message a data topic's sample carries: the plain message, or the
// rebuilt SealedMsg when `auth` is set. Nothing and `error` set when the
// sample breaks a limit, its kind is not one of the topic's, or its fields
// do not decode (a map delta's zlib stream).
std::optional<TeamMessage> from_sample(TeamTopic t, const void* sample, std::string* error = nullptr);

// The idlc descriptor of topic `t`'s sample type.
const dds_topic_descriptor_t& topic_descriptor(TeamTopic t);
// The sample's serialized size on the wire as Cyclone writes it: XCDR1 by
// Cyclone's own serializer (dds_stream_write over the type's ops), plus the
// 4-byte encapsulation header, padded to a multiple of 4.
uint32_t serialized_size(TeamTopic t, const void* sample);

}  // namespace dvlc::onboard

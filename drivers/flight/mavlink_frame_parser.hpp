#pragma once
// Finds MAVLink frames in a byte stream or in UDP datagrams (mavlink_codec.hpp
// decodes each): bytes before a frame start are skipped, a frame whose
// checksum fails is taken as a false start and the search resumes one byte
// after it, so a good frame behind garbage or a corrupted frame is found.
// A message this codec does not know (ATTITUDE, SYS_STATUS, ... which the
// autopilot streams) cannot be checked; it is skipped whole when a frame
// start (or the end of the data) follows it, else taken as a false start.
#include <cstdint>
#include <span>
#include <vector>

#include "drivers/flight/mavlink_codec.hpp"

namespace dvlc::drivers::mavlink {

struct FrameParserStats {
  uint64_t frames = 0;
  uint64_t garbage_bytes = 0;     // skipped outside any frame
  uint64_t bad_checksum = 0;
  uint64_t unknown_messages = 0;  // skipped whole (not checked)
  uint64_t unsupported_flags = 0;
  uint64_t truncated = 0;         // a datagram ended inside a frame
  uint64_t signed_frames = 0;     // accepted; the signature is not verified
};

class FrameParser {
 public:
  // A stream (serial, TCP): a frame may continue in the next call.
  std::vector<Frame> push(std::span<const uint8_t> bytes);
  // One UDP datagram: frames never span datagrams, nothing is kept after it.
  std::vector<Frame> push_datagram(std::span<const uint8_t> datagram);
  void reset() { buf_.clear(); }
  size_t buffered() const { return buf_.size(); }
  const FrameParserStats& stats() const { return stats_; }

 private:
  void scan(bool end_of_data, std::vector<Frame>& out);

  std::vector<uint8_t> buf_;
  FrameParserStats stats_;
};

}  // namespace dvlc::drivers::mavlink

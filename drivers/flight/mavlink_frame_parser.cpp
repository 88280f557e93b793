#include "drivers/flight/mavlink_frame_parser.hpp"

namespace dvlc::drivers::mavlink {

namespace {

bool is_stx(uint8_t b) { return b == kStxV2 || b == kStxV1; }

}  // namespace

std::vector<Frame> FrameParser::push(std::span<const uint8_t> bytes) {
  buf_.insert(buf_.end(), bytes.begin(), bytes.end());
  std::vector<Frame> out;
  scan(false, out);
  return out;
}

std::vector<Frame> FrameParser::push_datagram(std::span<const uint8_t> datagram) {
  buf_.insert(buf_.end(), datagram.begin(), datagram.end());
  std::vector<Frame> out;
  scan(true, out);
  buf_.clear();
  return out;
}

void FrameParser::scan(bool end_of_data, std::vector<Frame>& out) {
  size_t pos = 0;
  while (pos < buf_.size()) {
    if (!is_stx(buf_[pos])) {
      ++pos;
      ++stats_.garbage_bytes;
      continue;
    }
    const std::span<const uint8_t> rest(buf_.data() + pos, buf_.size() - pos);
    Frame f;
    size_t size = 0;
    switch (decode_frame(rest, f, size)) {
      case DecodeResult::Ok:
        if (f.incompat_flags & kIncompatSigned) ++stats_.signed_frames;
        ++stats_.frames;
        out.push_back(std::move(f));
        pos += size;
        break;
      case DecodeResult::NeedMore:
        if (!end_of_data) {
          buf_.erase(buf_.begin(), buf_.begin() + static_cast<std::ptrdiff_t>(pos));
          return;
        }
        ++stats_.truncated;  // or a false start near the end: look on behind it
        ++pos;
        break;
      case DecodeResult::UnknownMessage:
        if (pos + size == buf_.size() || is_stx(buf_[pos + size])) {
          ++stats_.unknown_messages;
          pos += size;
        } else {
          ++stats_.garbage_bytes;
          ++pos;
        }
        break;
      case DecodeResult::UnsupportedFlags:
        ++stats_.unsupported_flags;
        pos += size;
        break;
      case DecodeResult::BadChecksum:
      case DecodeResult::BadMagic:
        ++stats_.bad_checksum;
        ++pos;
        break;
    }
  }
  buf_.clear();
}

}  // namespace dvlc::drivers::mavlink

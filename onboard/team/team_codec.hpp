#pragma once
// The wire codec of team messages: each message as a CBOR map (nlohmann),
// map deltas' run-length bytes zlib-compressed inside. Pure functions; the
// in-memory link counts these sizes, the DDS link sends these bytes.
#include <optional>
#include <string>
#include <vector>

#include "onboard/team/messages.hpp"

namespace dvlc::onboard {

std::vector<uint8_t> encode_message(const TeamMessage& msg);
// Nothing (and `error` set) when the bytes are not a valid message.
std::optional<TeamMessage> decode_message(const std::vector<uint8_t>& bytes, std::string* error = nullptr);

// A map delta as it travels: its run-length bytes zlib-compressed.
struct CompressedMapDelta {
  uint32_t first_index = 0;
  uint32_t cell_count = 0;
  std::vector<uint8_t> zlib;  // zlib_compress(rle); empty when rle is
};
// encode_message() of the map delta whose rle compresses to `d.zlib`, byte for
// byte, without compressing again (the DDS link rebuilds an authenticated
// delta's payload from the bytes that travelled; zlib output is not the same
// across zlib builds).
std::vector<uint8_t> encode_compressed_map_delta(const CompressedMapDelta& d);
// The compressed form of a map delta's encode_message() bytes (the zlib stream
// is not inflated); nothing and `error` set when they are not a map delta.
std::optional<CompressedMapDelta> decode_compressed_map_delta(const std::vector<uint8_t>& bytes,
                                                              std::string* error = nullptr);

std::vector<uint8_t> zlib_compress(const std::vector<uint8_t>& in);
std::optional<std::vector<uint8_t>> zlib_decompress(const std::vector<uint8_t>& in, size_t max_out);

}  // namespace dvlc::onboard

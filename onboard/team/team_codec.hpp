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

std::vector<uint8_t> zlib_compress(const std::vector<uint8_t>& in);
std::optional<std::vector<uint8_t>> zlib_decompress(const std::vector<uint8_t>& in, size_t max_out);

}  // namespace dvlc::onboard

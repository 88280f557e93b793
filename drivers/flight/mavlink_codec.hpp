#pragma once
// MAVLink framing and the few messages a companion computer needs to fly a
// PX4 or ArduPilot autopilot by velocity setpoints, as a pure codec.
//
// A MAVLink 2 frame (all multi-byte fields little-endian):
//   offset size
//        0    1  STX 0xFD
//        1    1  payload length (after truncation)
//        2    1  incompat_flags (0x01 = signed; any other bit: the frame must be dropped)
//        3    1  compat_flags (ignored when not understood)
//        4    1  seq (+1 per frame sent, wraps)
//        5    1  sysid, 6: compid (the sender's)
//        7    3  msgid, 24 bits
//       10    n  payload: the message's fields sorted by type size, largest first
//                (uint64/double, then 32-bit, 16-bit, 8-bit; equal sizes in the XML's
//                order), extension fields after them in the XML's order; trailing
//                zero bytes removed on send (the first byte is always kept) and
//                zero-filled again on receive
//     10+n    2  checksum: CRC-16/MCRF4XX (X.25: poly 0x1021 reflected, init 0xFFFF,
//                no final xor) over bytes 1 .. 9+n, then the message's CRC_EXTRA byte
//     12+n   13  signature, only when incompat_flags & 0x01 (skipped, not verified)
// MAVLink 1 (STX 0xFE, 6-byte header: len, seq, sysid, compid, 8-bit msgid) is
// decoded too; an autopilot on an old link may still send it.
//
// Messages (common.xml), CRC_EXTRA, wire length and wire layout:
//   HEARTBEAT (0)                      50   9  custom_mode u32 @0, type @4, autopilot @5,
//                                              base_mode @6, system_status @7, mavlink_version @8
//   LOCAL_POSITION_NED (32)           185  28  time_boot_ms u32 @0, x y z vx vy vz f32 @4..24 (NED)
//   COMMAND_LONG (76)                 152  33  param1..7 f32 @0..24, command u16 @28,
//                                              target_system @30, target_component @31, confirmation @32
//   SET_POSITION_TARGET_LOCAL_NED (84) 143 53  time_boot_ms u32 @0, x y z vx vy vz afx afy afz
//                                              yaw yaw_rate f32 @4..44, type_mask u16 @48,
//                                              target_system @50, target_component @51, coordinate_frame @52
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace dvlc::drivers::mavlink {

constexpr uint8_t kStxV2 = 0xFD;
constexpr uint8_t kStxV1 = 0xFE;
constexpr size_t kHeaderSizeV2 = 10;  // STX .. msgid
constexpr size_t kHeaderSizeV1 = 6;
constexpr size_t kChecksumSize = 2;
constexpr size_t kSignatureSize = 13;
constexpr size_t kMaxPayload = 255;
constexpr size_t kMaxFrameSize = kHeaderSizeV2 + kMaxPayload + kChecksumSize + kSignatureSize;
constexpr uint8_t kIncompatSigned = 0x01;

// Message ids.
constexpr uint32_t kMsgHeartbeat = 0;
constexpr uint32_t kMsgLocalPositionNed = 32;
constexpr uint32_t kMsgCommandLong = 76;
constexpr uint32_t kMsgSetPositionTargetLocalNed = 84;

// Enumerations (common.xml / minimal.xml), the values this driver uses.
constexpr uint8_t kMavTypeGcs = 6;
constexpr uint8_t kMavTypeOnboardController = 18;
constexpr uint8_t kMavAutopilotGeneric = 0;
constexpr uint8_t kMavAutopilotArdupilotmega = 3;
constexpr uint8_t kMavAutopilotInvalid = 8;
constexpr uint8_t kMavAutopilotPx4 = 12;
constexpr uint8_t kMavStateActive = 4;
constexpr uint8_t kModeFlagCustomModeEnabled = 0x01;
constexpr uint8_t kModeFlagSafetyArmed = 0x80;
constexpr uint8_t kMavFrameLocalNed = 1;
constexpr uint8_t kMavFrameBodyNed = 8;
constexpr uint8_t kCompIdAutopilot1 = 1;
constexpr uint8_t kCompIdOnboardComputer = 191;
constexpr uint16_t kCmdDoSetMode = 176;
constexpr uint16_t kCmdComponentArmDisarm = 400;
// POSITION_TARGET_TYPEMASK: ignore position (x y z), acceleration (ax ay az)
// and yaw; use velocity and yaw rate. 0b0000'0101'1100'0111.
constexpr uint16_t kTypeMaskVelocityYawRate = 0x0001 | 0x0002 | 0x0004 | 0x0040 | 0x0080 | 0x0100 | 0x0400;

struct MessageSpec {
  uint32_t id;
  uint8_t crc_extra;
  uint8_t length;  // full payload length on the wire (no extensions here)
  const char* name;
};
// The spec of a message this codec knows, or null.
const MessageSpec* find_message(uint32_t id);

// CRC-16/MCRF4XX, MAVLink's "X.25" checksum.
uint16_t crc_accumulate(uint8_t byte, uint16_t crc);
uint16_t crc16(std::span<const uint8_t> bytes, uint16_t crc = 0xFFFF);

// A decoded frame. `payload` is zero-filled to the message's length.
struct Frame {
  uint8_t version = 2;
  uint8_t incompat_flags = 0, compat_flags = 0;
  uint8_t seq = 0, sysid = 0, compid = 0;
  uint32_t msgid = 0;
  std::vector<uint8_t> payload;
};

// The sender's identity and sequence number of one frame.
struct Header {
  uint8_t seq = 0, sysid = 0, compid = 0;
};

// One MAVLink 2 frame (unsigned): the payload's trailing zeros removed, the
// checksum with the message's CRC_EXTRA. Empty for a message id this codec
// does not know or a payload longer than 255 bytes.
std::vector<uint8_t> encode_frame(const Header& h, uint32_t msgid, std::span<const uint8_t> payload);

enum class DecodeResult { Ok, NeedMore, BadMagic, UnknownMessage, BadChecksum, UnsupportedFlags };
const char* decode_result_name(DecodeResult r);

// Decodes the frame that starts at bytes[0]. frame_size is set whenever the
// header could be read (everything but BadMagic and a short header): the
// bytes the frame occupies, signature included.
DecodeResult decode_frame(std::span<const uint8_t> bytes, Frame& out, size_t& frame_size);

// ---- Messages ----

struct Heartbeat {
  uint32_t custom_mode = 0;
  uint8_t type = 0, autopilot = 0, base_mode = 0, system_status = 0;
  uint8_t mavlink_version = 3;
};

struct LocalPositionNed {
  uint32_t time_boot_ms = 0;
  float x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0;  // m, m/s; north, east, down
};

struct CommandLong {
  std::array<float, 7> param{};
  uint16_t command = 0;
  uint8_t target_system = 0, target_component = 0, confirmation = 0;
};

struct SetPositionTargetLocalNed {
  uint32_t time_boot_ms = 0;
  float x = 0, y = 0, z = 0, vx = 0, vy = 0, vz = 0, afx = 0, afy = 0, afz = 0, yaw = 0, yaw_rate = 0;
  uint16_t type_mask = 0;
  uint8_t target_system = 0, target_component = 0, coordinate_frame = 0;
};

// Payloads (full length, untruncated).
std::array<uint8_t, 9> pack(const Heartbeat& m);
std::array<uint8_t, 28> pack(const LocalPositionNed& m);
std::array<uint8_t, 33> pack(const CommandLong& m);
std::array<uint8_t, 53> pack(const SetPositionTargetLocalNed& m);

// Whole frames (encode_frame of the packed payload).
std::vector<uint8_t> encode(const Header& h, const Heartbeat& m);
std::vector<uint8_t> encode(const Header& h, const LocalPositionNed& m);
std::vector<uint8_t> encode(const Header& h, const CommandLong& m);
std::vector<uint8_t> encode(const Header& h, const SetPositionTargetLocalNed& m);

// From a decoded frame; false when it holds another message.
bool unpack(const Frame& f, Heartbeat& out);
bool unpack(const Frame& f, LocalPositionNed& out);
bool unpack(const Frame& f, CommandLong& out);
bool unpack(const Frame& f, SetPositionTargetLocalNed& out);

}  // namespace dvlc::drivers::mavlink

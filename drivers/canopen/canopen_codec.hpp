#pragma once
// Pure CiA 301 frame codec: NMT, heartbeat, SYNC, EMCY, expedited SDO
// (upload, download, abort) and PDOs with their object mappings. Node ids are
// 1..127; every multi-byte field is little-endian, as CANopen requires.
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "hal/can_frame.hpp"

namespace dvlc::drivers::canopen {

// COB-ID function codes (predefined connection set).
constexpr uint32_t kNmtCobId = 0x000;
constexpr uint32_t kSyncCobId = 0x080;
constexpr uint32_t kEmcyBase = 0x080;
constexpr uint32_t kTpdoBase[4] = {0x180, 0x280, 0x380, 0x480};
constexpr uint32_t kRpdoBase[4] = {0x200, 0x300, 0x400, 0x500};
constexpr uint32_t kSdoTxBase = 0x580;  // server -> client (response)
constexpr uint32_t kSdoRxBase = 0x600;  // client -> server (request)
constexpr uint32_t kHeartbeatBase = 0x700;

enum class NmtCommand : uint8_t {
  Start = 0x01,
  Stop = 0x02,
  EnterPreOperational = 0x80,
  ResetNode = 0x81,
  ResetCommunication = 0x82,
};

enum class NmtState : uint8_t { BootUp = 0x00, Stopped = 0x04, Operational = 0x05, PreOperational = 0x7F };

const char* to_string(NmtCommand c);
const char* to_string(NmtState s);

struct NmtMessage {
  NmtCommand command;
  uint8_t node;  // 0 = all nodes
};

hal::CanFrame encode_nmt(NmtCommand cmd, uint8_t node);
std::optional<NmtMessage> decode_nmt(const hal::CanFrame& f);

hal::CanFrame encode_heartbeat(uint8_t node, NmtState state);
struct Heartbeat {
  uint8_t node;
  NmtState state;
};
std::optional<Heartbeat> decode_heartbeat(const hal::CanFrame& f);

hal::CanFrame encode_sync(std::optional<uint8_t> counter = std::nullopt);
bool is_sync(const hal::CanFrame& f);

struct Emcy {
  uint8_t node = 0;
  uint16_t error_code = 0;     // 0x0000 = error reset / no error
  uint8_t error_register = 0;  // object 0x1001
  std::array<uint8_t, 5> vendor{};
};
hal::CanFrame encode_emcy(const Emcy& e);
std::optional<Emcy> decode_emcy(const hal::CanFrame& f);
std::string emcy_text(uint16_t error_code);

// ---- SDO (expedited only; segmented requests are answered with an abort) ----
enum class SdoKind { DownloadRequest, DownloadResponse, UploadRequest, UploadResponse, Abort };

struct SdoMessage {
  SdoKind kind = SdoKind::UploadRequest;
  uint16_t index = 0;
  uint8_t subindex = 0;
  uint32_t value = 0;   // data (download request / upload response) or abort code
  uint8_t size = 0;     // 1..4 bytes of data, 0 when not indicated
  uint8_t node = 0;     // from the COB-ID
  bool from_server = false;
};

// Standard SDO abort codes (CiA 301, table 22).
namespace sdo_abort {
constexpr uint32_t kToggleBit = 0x05030000;
constexpr uint32_t kTimeout = 0x05040000;
constexpr uint32_t kBadCommand = 0x05040001;
constexpr uint32_t kOutOfMemory = 0x05040005;
constexpr uint32_t kUnsupportedAccess = 0x06010000;
constexpr uint32_t kWriteOnly = 0x06010001;
constexpr uint32_t kReadOnly = 0x06010002;
constexpr uint32_t kNoObject = 0x06020000;
constexpr uint32_t kNotMappable = 0x06040041;
constexpr uint32_t kPdoTooLong = 0x06040042;
constexpr uint32_t kIncompatible = 0x06040043;
constexpr uint32_t kHardware = 0x06060000;
constexpr uint32_t kLengthMismatch = 0x06070010;
constexpr uint32_t kLengthTooHigh = 0x06070012;
constexpr uint32_t kLengthTooLow = 0x06070013;
constexpr uint32_t kNoSubindex = 0x06090011;
constexpr uint32_t kInvalidValue = 0x06090030;
constexpr uint32_t kValueTooHigh = 0x06090031;
constexpr uint32_t kValueTooLow = 0x06090032;
constexpr uint32_t kGeneral = 0x08000000;
constexpr uint32_t kCannotStore = 0x08000020;
constexpr uint32_t kLocalControl = 0x08000021;
constexpr uint32_t kDeviceState = 0x08000022;
}  // namespace sdo_abort

// "0x06020000 object does not exist in the object dictionary".
std::string sdo_abort_text(uint32_t code);

hal::CanFrame encode_sdo_download_request(uint8_t node, uint16_t index, uint8_t sub, uint32_t value, uint8_t size);
hal::CanFrame encode_sdo_download_response(uint8_t node, uint16_t index, uint8_t sub);
hal::CanFrame encode_sdo_upload_request(uint8_t node, uint16_t index, uint8_t sub);
hal::CanFrame encode_sdo_upload_response(uint8_t node, uint16_t index, uint8_t sub, uint32_t value, uint8_t size);
hal::CanFrame encode_sdo_abort(uint8_t node, uint16_t index, uint8_t sub, uint32_t code, bool from_server);
// Any frame on 0x581..0x5FF or 0x601..0x67F; nullopt for others or an
// unsupported command specifier (segmented/block transfer).
std::optional<SdoMessage> decode_sdo(const hal::CanFrame& f);

// ---- PDO ----
struct PdoEntry {
  uint16_t index = 0;
  uint8_t subindex = 0;
  uint8_t bits = 0;  // 8, 16 or 32
  // The value of a mapping object entry (0x1600:n / 0x1A00:n): index<<16 | sub<<8 | bits.
  uint32_t mapping_value() const { return (uint32_t(index) << 16) | (uint32_t(subindex) << 8) | bits; }
  static PdoEntry from_mapping_value(uint32_t v) {
    return {static_cast<uint16_t>(v >> 16), static_cast<uint8_t>(v >> 8), static_cast<uint8_t>(v)};
  }
};

using PdoMapping = std::vector<PdoEntry>;

std::size_t pdo_length(const PdoMapping& m);  // bytes, or 0 when > 8 or not byte-aligned
// Packs the values (one per entry, low bits used) in mapping order.
std::optional<hal::CanFrame> encode_pdo(uint32_t cob_id, const PdoMapping& m, std::span<const uint32_t> values);
// Unpacks; nullopt when the frame is shorter than the mapping.
std::optional<std::vector<uint32_t>> decode_pdo(const hal::CanFrame& f, const PdoMapping& m);

// Sign-extend a value of `bits` bits.
int32_t sign_extend(uint32_t v, uint8_t bits);

}  // namespace dvlc::drivers::canopen

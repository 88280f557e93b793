#include "drivers/canopen/canopen_codec.hpp"

#include <cstdio>

namespace dvlc::drivers::canopen {

namespace {
void put_u16(hal::CanFrame& f, int at, uint16_t v) {
  f.data[at] = static_cast<uint8_t>(v);
  f.data[at + 1] = static_cast<uint8_t>(v >> 8);
}
void put_u32(hal::CanFrame& f, int at, uint32_t v) {
  for (int i = 0; i < 4; ++i) f.data[at + i] = static_cast<uint8_t>(v >> (8 * i));
}
uint16_t get_u16(const hal::CanFrame& f, int at) { return static_cast<uint16_t>(f.data[at] | (f.data[at + 1] << 8)); }
uint32_t get_u32(const hal::CanFrame& f, int at) {
  uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= uint32_t(f.data[at + i]) << (8 * i);
  return v;
}
bool valid_node(uint32_t n) { return n >= 1 && n <= 127; }
hal::CanFrame frame(uint32_t id, uint8_t len) {
  hal::CanFrame f;
  f.id = id;
  f.len = len;
  return f;
}
hal::CanFrame sdo_frame(uint32_t id, uint8_t cs, uint16_t index, uint8_t sub) {
  auto f = frame(id, 8);
  f.data[0] = cs;
  put_u16(f, 1, index);
  f.data[3] = sub;
  return f;
}
uint32_t mask_bytes(uint32_t v, uint8_t size) { return size >= 4 || size == 0 ? v : v & ((1u << (8 * size)) - 1); }
}  // namespace

const char* to_string(NmtCommand c) {
  switch (c) {
    case NmtCommand::Start: return "start";
    case NmtCommand::Stop: return "stop";
    case NmtCommand::EnterPreOperational: return "enter-pre-operational";
    case NmtCommand::ResetNode: return "reset-node";
    case NmtCommand::ResetCommunication: return "reset-communication";
  }
  return "?";
}

const char* to_string(NmtState s) {
  switch (s) {
    case NmtState::BootUp: return "boot-up";
    case NmtState::Stopped: return "stopped";
    case NmtState::Operational: return "operational";
    case NmtState::PreOperational: return "pre-operational";
  }
  return "?";
}

hal::CanFrame encode_nmt(NmtCommand cmd, uint8_t node) {
  auto f = frame(kNmtCobId, 2);
  f.data[0] = static_cast<uint8_t>(cmd);
  f.data[1] = node;
  return f;
}

std::optional<NmtMessage> decode_nmt(const hal::CanFrame& f) {
  if (f.extended || f.rtr || f.id != kNmtCobId || f.len != 2 || f.data[1] > 127) return std::nullopt;
  switch (f.data[0]) {
    case 0x01: case 0x02: case 0x80: case 0x81: case 0x82:
      return NmtMessage{static_cast<NmtCommand>(f.data[0]), f.data[1]};
    default: return std::nullopt;
  }
}

hal::CanFrame encode_heartbeat(uint8_t node, NmtState state) {
  auto f = frame(kHeartbeatBase + node, 1);
  f.data[0] = static_cast<uint8_t>(state);
  return f;
}

std::optional<Heartbeat> decode_heartbeat(const hal::CanFrame& f) {
  if (f.extended || f.rtr || f.len != 1 || f.id < kHeartbeatBase + 1 || f.id > kHeartbeatBase + 127)
    return std::nullopt;
  const uint8_t s = f.data[0] & 0x7F;  // bit 7 is the node-guarding toggle
  if (s != 0x00 && s != 0x04 && s != 0x05 && s != 0x7F) return std::nullopt;
  return Heartbeat{static_cast<uint8_t>(f.id - kHeartbeatBase), static_cast<NmtState>(s)};
}

hal::CanFrame encode_sync(std::optional<uint8_t> counter) {
  auto f = frame(kSyncCobId, counter ? 1 : 0);
  if (counter) f.data[0] = *counter;
  return f;
}

bool is_sync(const hal::CanFrame& f) { return !f.extended && !f.rtr && f.id == kSyncCobId && f.len <= 1; }

hal::CanFrame encode_emcy(const Emcy& e) {
  auto f = frame(kEmcyBase + e.node, 8);
  put_u16(f, 0, e.error_code);
  f.data[2] = e.error_register;
  for (int i = 0; i < 5; ++i) f.data[3 + i] = e.vendor[i];
  return f;
}

std::optional<Emcy> decode_emcy(const hal::CanFrame& f) {
  if (f.extended || f.rtr || f.len != 8 || f.id < kEmcyBase + 1 || f.id > kEmcyBase + 127) return std::nullopt;
  Emcy e;
  e.node = static_cast<uint8_t>(f.id - kEmcyBase);
  e.error_code = get_u16(f, 0);
  e.error_register = f.data[2];
  for (int i = 0; i < 5; ++i) e.vendor[i] = f.data[3 + i];
  return e;
}

std::string emcy_text(uint16_t code) {
  const char* t = "device-specific error";
  if (code == 0x0000) t = "error reset / no error";
  else if ((code & 0xFF00) == 0x1000) t = "generic error";
  else if ((code & 0xF000) == 0x2000) t = "current";
  else if ((code & 0xF000) == 0x3000) t = "voltage";
  else if ((code & 0xF000) == 0x4000) t = "temperature";
  else if ((code & 0xFF00) == 0x5000) t = "device hardware";
  else if ((code & 0xFF00) == 0x7300) t = "sensor (encoder)";
  else if (code == 0x8110) t = "CAN overrun (objects lost)";
  else if (code == 0x8120) t = "CAN in error passive mode";
  else if (code == 0x8130) t = "life guard or heartbeat error";
  else if (code == 0x8140) t = "recovered from bus-off";
  else if (code == 0x8250) t = "RPDO timeout";
  else if ((code & 0xFF00) == 0x8100) t = "communication";
  else if ((code & 0xFF00) == 0x8200) t = "protocol error";
  else if ((code & 0xFF00) == 0x8400) t = "velocity/speed controller";
  else if ((code & 0xFF00) == 0x8600) t = "positioning controller";
  else if ((code & 0xFF00) == 0x8700) t = "sync controller";
  char buf[96];
  std::snprintf(buf, sizeof buf, "EMCY 0x%04X %s", code, t);
  return buf;
}

std::string sdo_abort_text(uint32_t code) {
  const char* t = "unknown abort code";
  switch (code) {
    case sdo_abort::kToggleBit: t = "toggle bit not alternated"; break;
    case sdo_abort::kTimeout: t = "SDO protocol timed out"; break;
    case sdo_abort::kBadCommand: t = "client/server command specifier not valid or unknown"; break;
    case sdo_abort::kOutOfMemory: t = "out of memory"; break;
    case sdo_abort::kUnsupportedAccess: t = "unsupported access to an object"; break;
    case sdo_abort::kWriteOnly: t = "attempt to read a write-only object"; break;
    case sdo_abort::kReadOnly: t = "attempt to write a read-only object"; break;
    case sdo_abort::kNoObject: t = "object does not exist in the object dictionary"; break;
    case sdo_abort::kNotMappable: t = "object cannot be mapped to the PDO"; break;
    case sdo_abort::kPdoTooLong: t = "number and length of mapped objects would exceed the PDO length"; break;
    case sdo_abort::kIncompatible: t = "general parameter incompatibility"; break;
    case sdo_abort::kHardware: t = "access failed due to a hardware error"; break;
    case sdo_abort::kLengthMismatch: t = "data type does not match, length of service parameter does not match"; break;
    case sdo_abort::kLengthTooHigh: t = "data type does not match, length of service parameter too high"; break;
    case sdo_abort::kLengthTooLow: t = "data type does not match, length of service parameter too low"; break;
    case sdo_abort::kNoSubindex: t = "sub-index does not exist"; break;
    case sdo_abort::kInvalidValue: t = "invalid value for parameter"; break;
    case sdo_abort::kValueTooHigh: t = "value of parameter written too high"; break;
    case sdo_abort::kValueTooLow: t = "value of parameter written too low"; break;
    case sdo_abort::kGeneral: t = "general error"; break;
    case sdo_abort::kCannotStore: t = "data cannot be transferred or stored to the application"; break;
    case sdo_abort::kLocalControl: t = "data cannot be transferred or stored because of local control"; break;
    case sdo_abort::kDeviceState: t = "data cannot be transferred or stored in the present device state"; break;
    default: break;
  }
  char buf[128];
  std::snprintf(buf, sizeof buf, "0x%08X %s", code, t);
  return buf;
}

// Command specifier byte: ccs/scs in bits 7..5, n (unused bytes) in 3..2,
// e (expedited) bit 1, s (size indicated) bit 0.
hal::CanFrame encode_sdo_download_request(uint8_t node, uint16_t index, uint8_t sub, uint32_t value, uint8_t size) {
  size = size < 1 || size > 4 ? 4 : size;
  auto f = sdo_frame(kSdoRxBase + node, static_cast<uint8_t>(0x20 | ((4 - size) << 2) | 0x03), index, sub);
  put_u32(f, 4, mask_bytes(value, size));
  return f;
}

hal::CanFrame encode_sdo_download_response(uint8_t node, uint16_t index, uint8_t sub) {
  return sdo_frame(kSdoTxBase + node, 0x60, index, sub);
}

hal::CanFrame encode_sdo_upload_request(uint8_t node, uint16_t index, uint8_t sub) {
  return sdo_frame(kSdoRxBase + node, 0x40, index, sub);
}

hal::CanFrame encode_sdo_upload_response(uint8_t node, uint16_t index, uint8_t sub, uint32_t value, uint8_t size) {
  size = size < 1 || size > 4 ? 4 : size;
  auto f = sdo_frame(kSdoTxBase + node, static_cast<uint8_t>(0x40 | ((4 - size) << 2) | 0x03), index, sub);
  put_u32(f, 4, mask_bytes(value, size));
  return f;
}

hal::CanFrame encode_sdo_abort(uint8_t node, uint16_t index, uint8_t sub, uint32_t code, bool from_server) {
  auto f = sdo_frame((from_server ? kSdoTxBase : kSdoRxBase) + node, 0x80, index, sub);
  put_u32(f, 4, code);
  return f;
}

std::optional<SdoMessage> decode_sdo(const hal::CanFrame& f) {
  if (f.extended || f.rtr || f.len != 8) return std::nullopt;
  SdoMessage m;
  if (f.id > kSdoTxBase && f.id <= kSdoTxBase + 127) {
    m.from_server = true;
    m.node = static_cast<uint8_t>(f.id - kSdoTxBase);
  } else if (f.id > kSdoRxBase && f.id <= kSdoRxBase + 127) {
    m.node = static_cast<uint8_t>(f.id - kSdoRxBase);
  } else {
    return std::nullopt;
  }
  if (!valid_node(m.node)) return std::nullopt;
  const uint8_t cs = f.data[0];
  m.index = get_u16(f, 1);
  m.subindex = f.data[3];
  const uint32_t raw = get_u32(f, 4);
  const uint8_t ccs = cs >> 5;
  const bool expedited = cs & 0x02, sized = cs & 0x01;
  const uint8_t size = sized ? static_cast<uint8_t>(4 - ((cs >> 2) & 0x03)) : 0;
  if (cs == 0x80) {
    m.kind = SdoKind::Abort;
    m.value = raw;
    return m;
  }
  if (!m.from_server) {
    if (ccs == 1 && expedited) {  // initiate download, expedited
      m.kind = SdoKind::DownloadRequest;
      m.size = size;
      m.value = mask_bytes(raw, size);
      return m;
    }
    if (ccs == 2 && (cs & 0x1F) == 0) {
      m.kind = SdoKind::UploadRequest;
      return m;
    }
    return std::nullopt;
  }
  if (ccs == 3 && (cs & 0x1F) == 0) {
    m.kind = SdoKind::DownloadResponse;
    return m;
  }
  if (ccs == 2 && expedited) {
    m.kind = SdoKind::UploadResponse;
    m.size = size;
    m.value = mask_bytes(raw, size);
    return m;
  }
  return std::nullopt;
}

std::size_t pdo_length(const PdoMapping& m) {
  std::size_t bits = 0;
  for (const auto& e : m) {
    if (e.bits == 0 || e.bits % 8 != 0 || e.bits > 32) return 0;
    bits += e.bits;
  }
  return bits > 64 ? 0 : bits / 8;
}

std::optional<hal::CanFrame> encode_pdo(uint32_t cob_id, const PdoMapping& m, std::span<const uint32_t> values) {
  const std::size_t len = pdo_length(m);
  if ((len == 0 && !m.empty()) || values.size() != m.size()) return std::nullopt;
  auto f = frame(cob_id & hal::kCanSffMask, static_cast<uint8_t>(len));
  std::size_t at = 0;
  for (std::size_t i = 0; i < m.size(); ++i)
    for (int b = 0; b < m[i].bits / 8; ++b) f.data[at++] = static_cast<uint8_t>(values[i] >> (8 * b));
  return f;
}

std::optional<std::vector<uint32_t>> decode_pdo(const hal::CanFrame& f, const PdoMapping& m) {
  const std::size_t len = pdo_length(m);
  if ((len == 0 && !m.empty()) || f.len < len || f.rtr) return std::nullopt;
  std::vector<uint32_t> out;
  std::size_t at = 0;
  for (const auto& e : m) {
    uint32_t v = 0;
    for (int b = 0; b < e.bits / 8; ++b) v |= uint32_t(f.data[at++]) << (8 * b);
    out.push_back(v);
  }
  return out;
}

int32_t sign_extend(uint32_t v, uint8_t bits) {
  if (bits >= 32) return static_cast<int32_t>(v);
  const uint32_t m = 1u << (bits - 1);
  v &= (1u << bits) - 1;
  return static_cast<int32_t>((v ^ m) - m);
}

}  // namespace dvlc::drivers::canopen

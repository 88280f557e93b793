// MAVLink 2 codec: byte-exact frames, CRC_EXTRA, truncation, the stream
// parser, the ENU -> NED setpoint and the autopilot's modes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "drivers/flight/autopilot_mode.hpp"
#include "drivers/flight/mavlink_codec.hpp"
#include "drivers/flight/mavlink_frame_parser.hpp"
#include "drivers/flight/velocity_setpoint.hpp"

using namespace dvlc::drivers::mavlink;

namespace {

using Bytes = std::vector<uint8_t>;

Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

Frame decode_ok(const Bytes& b) {
  Frame f;
  size_t size = 0;
  EXPECT_EQ(decode_frame(b, f, size), DecodeResult::Ok);
  EXPECT_EQ(size, b.size());
  return f;
}

}  // namespace

TEST(MavlinkCrc, IsCrc16Mcrf4xx) {
  // The catalogue check value of CRC-16/MCRF4XX over "123456789".
  const char* s = "123456789";
  EXPECT_EQ(crc16(std::span(reinterpret_cast<const uint8_t*>(s), 9)), 0x6F91);
  // First step by hand: crc 0xFFFF, byte 0x09: tmp = 0x09 ^ 0xFF = 0xF6;
  // tmp ^= (tmp << 4) & 0xFF = 0xF6 ^ 0x60 = 0x96;
  // crc = 0x00FF ^ 0x9600 ^ 0x04B0 ^ 0x0009 = 0x9246.
  EXPECT_EQ(crc_accumulate(0x09, 0xFFFF), 0x9246);
}

TEST(MavlinkCodec, MessageTableMatchesCommonXml) {
  // CRC_EXTRA and lengths of the generated C library (MAVLINK_MSG_ID_*_CRC / _LEN).
  ASSERT_NE(find_message(0), nullptr);
  EXPECT_EQ(find_message(0)->crc_extra, 50);
  EXPECT_EQ(find_message(0)->length, 9);
  EXPECT_EQ(find_message(32)->crc_extra, 185);
  EXPECT_EQ(find_message(32)->length, 28);
  EXPECT_EQ(find_message(76)->crc_extra, 152);
  EXPECT_EQ(find_message(76)->length, 33);
  EXPECT_EQ(find_message(84)->crc_extra, 143);
  EXPECT_EQ(find_message(84)->length, 53);
  EXPECT_EQ(find_message(30), nullptr);  // ATTITUDE: not known here
  EXPECT_EQ(kTypeMaskVelocityYawRate, 1479);  // 0b0000'0101'1100'0111
}

TEST(MavlinkCodec, CompanionHeartbeatByHand) {
  // Our HEARTBEAT, seq 0, sysid 1, compid 191 (MAV_COMP_ID_ONBOARD_COMPUTER):
  // type 18 (ONBOARD_CONTROLLER), autopilot 8 (INVALID), base_mode 0,
  // custom_mode 0, system_status 4 (ACTIVE), mavlink_version 3.
  // Payload in wire order (uint32 first): custom_mode 00 00 00 00, type 12,
  // autopilot 08, base_mode 00, system_status 04, mavlink_version 03 — 9
  // bytes, the last non-zero, so nothing is truncated.
  // Header: FD, len 09, incompat 00, compat 00, seq 00, sysid 01, compid BF,
  // msgid 00 00 00.
  // CRC-16/MCRF4XX from 0xFFFF over len .. payload, then CRC_EXTRA 50 (0x32),
  // byte -> crc after it:
  //   09->9246 00->27A0 00->A52D 00->FA42 01->7065 BF->79A7 00->D1CC 00->0CB1
  //   00->A40E | 00->E9DA 00->793E 00->D884 00->C2F4 12->82FA 08->D41F
  //   00->E8A2 04->C0D4 03->A2F2 | 32->C6AE
  // so the checksum is 0xC6AE, sent low byte first: AE C6. (The same bytes
  // come out of an independent encoder, node-mavlink 2.3.0.)
  const Bytes expected{0xFD, 0x09, 0x00, 0x00, 0x00, 0x01, 0xBF, 0x00, 0x00, 0x00, 0x00,
                       0x00, 0x00, 0x00, 0x12, 0x08, 0x00, 0x04, 0x03, 0xAE, 0xC6};
  Heartbeat hb;
  hb.type = kMavTypeOnboardController;
  hb.autopilot = kMavAutopilotInvalid;
  hb.system_status = kMavStateActive;
  EXPECT_EQ(encode({0, 1, kCompIdOnboardComputer}, hb), expected);
  const Frame f = decode_ok(expected);
  EXPECT_EQ(f.version, 2);
  EXPECT_EQ(f.sysid, 1);
  EXPECT_EQ(f.compid, 191);
  EXPECT_EQ(f.msgid, kMsgHeartbeat);
  Heartbeat back;
  ASSERT_TRUE(unpack(f, back));
  EXPECT_EQ(back.type, 18);
  EXPECT_EQ(back.autopilot, 8);
  EXPECT_EQ(back.system_status, 4);
  EXPECT_EQ(back.mavlink_version, 3);
}

TEST(MavlinkCodec, Px4HeartbeatFromAReferenceEncoder) {
  // node-mavlink 2.3.0: quadrotor, PX4, base_mode 0x9D (armed, custom mode),
  // custom_mode OFFBOARD (6 << 16), ACTIVE; seq 7, sysid 1, compid 1.
  const Bytes px4{0xFD, 0x09, 0x00, 0x00, 0x07, 0x01, 0x01, 0x00, 0x00, 0x00, 0x00,
                  0x00, 0x06, 0x00, 0x02, 0x0C, 0x9D, 0x04, 0x03, 0x04, 0x77};
  Heartbeat hb;
  ASSERT_TRUE(unpack(decode_ok(px4), hb));
  EXPECT_EQ(hb.custom_mode, 6u << 16);
  EXPECT_EQ(hb.type, 2);
  EXPECT_EQ(hb.autopilot, kMavAutopilotPx4);
  EXPECT_EQ(encode({7, 1, 1}, hb), px4);
  const auto m = describe(hb);
  EXPECT_EQ(m.autopilot, "PX4");
  EXPECT_EQ(m.mode, "OFFBOARD");
  EXPECT_TRUE(m.armed);
  EXPECT_TRUE(m.takes_setpoints);
  EXPECT_TRUE(is_flight_controller(hb));
}

TEST(MavlinkCodec, SetPositionTargetFieldOrderAndTruncation) {
  // node-mavlink 2.3.0: time_boot_ms 1234, vx 0.5, vy 1.0, vz -0.25,
  // yaw_rate -0.5, type_mask 1479, target 1/1, MAV_FRAME_LOCAL_NED; seq 3,
  // sysid 1, compid 191. Nothing trails as zero (coordinate_frame is last).
  const Bytes expected{0xFD, 0x35, 0x00, 0x00, 0x03, 0x01, 0xBF, 0x54, 0x00, 0x00, 0xD2, 0x04, 0x00, 0x00,
                       0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                       0x00, 0x3F, 0x00, 0x00, 0x80, 0x3F, 0x00, 0x00, 0x80, 0xBE, 0x00, 0x00, 0x00, 0x00,
                       0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                       0x00, 0xBF, 0xC7, 0x05, 0x01, 0x01, 0x01, 0xD0, 0xFD};
  SetPositionTargetLocalNed sp;
  sp.time_boot_ms = 1234;
  sp.vx = 0.5f;
  sp.vy = 1.0f;
  sp.vz = -0.25f;
  sp.yaw_rate = -0.5f;
  sp.type_mask = kTypeMaskVelocityYawRate;
  sp.target_system = 1;
  sp.target_component = 1;
  sp.coordinate_frame = kMavFrameLocalNed;
  EXPECT_EQ(encode({3, 1, 191}, sp), expected);
  SetPositionTargetLocalNed back;
  ASSERT_TRUE(unpack(decode_ok(expected), back));
  EXPECT_EQ(back.vx, 0.5f);
  EXPECT_EQ(back.vy, 1.0f);
  EXPECT_EQ(back.vz, -0.25f);
  EXPECT_EQ(back.yaw_rate, -0.5f);
  EXPECT_EQ(back.type_mask, 1479);
  EXPECT_EQ(back.coordinate_frame, 1);
}

TEST(MavlinkCodec, TrailingZerosAreTruncatedAndRestored) {
  // COMMAND_LONG arm (400, param1 1): confirmation 0 is the last byte -> 32
  // bytes on the wire. node-mavlink 2.3.0, seq 9, sysid 1, compid 191.
  const Bytes arm{0xFD, 0x20, 0x00, 0x00, 0x09, 0x01, 0xBF, 0x4C, 0x00, 0x00, 0x00, 0x00, 0x80, 0x3F,
                  0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00,
                  0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0x90, 0x01, 0x01, 0x01,
                  0x38, 0x5C};
  CommandLong c;
  c.param[0] = 1;
  c.command = kCmdComponentArmDisarm;
  c.target_system = 1;
  c.target_component = 1;
  EXPECT_EQ(encode({9, 1, 191}, c), arm);
  const Frame f = decode_ok(arm);
  EXPECT_EQ(f.payload.size(), 33u);  // zero-filled back to the full length
  CommandLong back;
  ASSERT_TRUE(unpack(f, back));
  EXPECT_EQ(back.command, 400);
  EXPECT_EQ(back.param[0], 1.0f);
  EXPECT_EQ(back.confirmation, 0);

  // LOCAL_POSITION_NED with vz 0: 24 of 28 bytes (node-mavlink 2.3.0).
  const Bytes lp{0xFD, 0x18, 0x00, 0x00, 0x02, 0x01, 0x01, 0x20, 0x00, 0x00, 0x88, 0x13, 0x00, 0x00,
                 0x00, 0x00, 0xC0, 0x3F, 0x00, 0x00, 0x00, 0xC0, 0x00, 0x00, 0x40, 0xC0, 0xCD, 0xCC,
                 0xCC, 0x3D, 0xCD, 0xCC, 0x4C, 0x3E, 0xFE, 0xF1};
  LocalPositionNed p;
  ASSERT_TRUE(unpack(decode_ok(lp), p));
  EXPECT_EQ(p.time_boot_ms, 5000u);
  EXPECT_EQ(p.x, 1.5f);
  EXPECT_EQ(p.y, -2.0f);
  EXPECT_EQ(p.z, -3.0f);
  EXPECT_FLOAT_EQ(p.vy, 0.2f);
  EXPECT_EQ(p.vz, 0.0f);
  EXPECT_EQ(encode({2, 1, 1}, p), lp);

  // An all-zero payload keeps its first byte (the C library's rule).
  Heartbeat zero;
  zero.mavlink_version = 0;
  const Bytes z = encode({0, 1, 1}, zero);
  ASSERT_EQ(z.size(), 13u);
  EXPECT_EQ(z[1], 1);
  Heartbeat zb;
  ASSERT_TRUE(unpack(decode_ok(z), zb));
  EXPECT_EQ(zb.mavlink_version, 0);
  // ... and a sender that removes it too (len 0) is still understood.
  const Bytes empty{0xFD, 0x00, 0x00, 0x00, 0x00, 0x01, 0x01, 0x00, 0x00, 0x00, 0x79, 0x81};
  ASSERT_TRUE(unpack(decode_ok(empty), zb));
  EXPECT_EQ(zb.custom_mode, 0u);
}

TEST(MavlinkCodec, RoundTripsEveryMessage) {
  SetPositionTargetLocalNed sp;
  sp.time_boot_ms = 0xFFFFFFFF;
  sp.x = 1;
  sp.y = -2;
  sp.z = 3.5f;
  sp.vx = -0.125f;
  sp.afz = 9.81f;
  sp.yaw = -3.1f;
  sp.type_mask = 0xFFFF;
  sp.target_system = 255;
  sp.target_component = 0;
  sp.coordinate_frame = 0;  // trailing zeros: truncated
  const Bytes b = encode({200, 42, 43}, sp);
  EXPECT_LT(b.size(), 10u + 53u + 2u);
  const Frame f = decode_ok(b);
  EXPECT_EQ(f.seq, 200);
  EXPECT_EQ(f.sysid, 42);
  EXPECT_EQ(f.compid, 43);
  SetPositionTargetLocalNed r;
  ASSERT_TRUE(unpack(f, r));
  EXPECT_EQ(std::memcmp(pack(r).data(), pack(sp).data(), 53), 0);
  Heartbeat not_it;
  EXPECT_FALSE(unpack(f, not_it));

  CommandLong c;
  c.param = {1, 2, 3, 4, 5, 6, 7};
  c.command = kCmdDoSetMode;
  c.target_system = 1;
  c.target_component = 1;
  c.confirmation = 3;
  CommandLong cr;
  ASSERT_TRUE(unpack(decode_ok(encode({1, 1, 191}, c)), cr));
  EXPECT_EQ(cr.param, c.param);
  EXPECT_EQ(cr.command, 176);
  EXPECT_EQ(cr.confirmation, 3);
}

TEST(MavlinkCodec, RejectsBadChecksumShortFramesAndUnknownFlags) {
  Heartbeat hb;
  hb.type = 2;
  hb.autopilot = kMavAutopilotPx4;
  const Bytes good = encode({0, 1, 1}, hb);
  Frame f;
  size_t size = 0;
  for (size_t i = 1; i < good.size(); ++i) {  // any corrupted byte fails the checksum
    Bytes bad = good;
    bad[i] ^= 0x10;
    const auto r = decode_frame(bad, f, size);
    EXPECT_TRUE(r == DecodeResult::BadChecksum || r == DecodeResult::NeedMore || r == DecodeResult::UnknownMessage)
        << "byte " << i << ": " << decode_result_name(r);
    EXPECT_NE(r, DecodeResult::Ok);
  }
  // A CRC computed with another CRC_EXTRA (as for a different message definition).
  Bytes wrong_extra = good;
  uint16_t crc = crc16(std::span(good).subspan(1, good.size() - 3));
  crc = crc_accumulate(51, crc);
  wrong_extra[good.size() - 2] = static_cast<uint8_t>(crc);
  wrong_extra[good.size() - 1] = static_cast<uint8_t>(crc >> 8);
  EXPECT_EQ(decode_frame(wrong_extra, f, size), DecodeResult::BadChecksum);

  EXPECT_EQ(decode_frame(std::span(good).first(good.size() - 1), f, size), DecodeResult::NeedMore);
  EXPECT_EQ(decode_frame(std::span(good).first(5), f, size), DecodeResult::NeedMore);
  EXPECT_EQ(decode_frame(Bytes{0x55, 0x01}, f, size), DecodeResult::BadMagic);

  // incompat_flags 0x02 is not defined: dropped even with a valid checksum.
  Bytes flags = good;
  flags[2] = 0x02;
  crc = crc_accumulate(50, crc16(std::span(flags).subspan(1, flags.size() - 3)));
  flags[flags.size() - 2] = static_cast<uint8_t>(crc);
  flags[flags.size() - 1] = static_cast<uint8_t>(crc >> 8);
  EXPECT_EQ(decode_frame(flags, f, size), DecodeResult::UnsupportedFlags);
  EXPECT_EQ(size, flags.size());
}

TEST(MavlinkCodec, SignedFramesAndMavlink1) {
  Heartbeat hb;
  hb.type = 2;
  hb.autopilot = kMavAutopilotArdupilotmega;
  hb.custom_mode = kCopterModeGuided;
  Bytes s = encode({5, 1, 1}, hb);
  s[2] = kIncompatSigned;
  const uint16_t crc = crc_accumulate(50, crc16(std::span(s).subspan(1, s.size() - 3)));
  s[s.size() - 2] = static_cast<uint8_t>(crc);
  s[s.size() - 1] = static_cast<uint8_t>(crc >> 8);
  Frame f;
  size_t size = 0;
  EXPECT_EQ(decode_frame(s, f, size), DecodeResult::NeedMore);  // the 13-byte signature is missing
  s.resize(s.size() + kSignatureSize, 0xAA);
  EXPECT_EQ(decode_frame(s, f, size), DecodeResult::Ok);
  EXPECT_EQ(size, s.size());

  // MAVLink 1: FE len seq sysid compid msgid payload crc (no truncation).
  Bytes v1{kStxV1, 9, 4, 1, 1, 0};
  const auto p = pack(hb);
  v1.insert(v1.end(), p.begin(), p.end());
  const uint16_t c1 = crc_accumulate(50, crc16(std::span(v1).subspan(1)));
  v1.push_back(static_cast<uint8_t>(c1));
  v1.push_back(static_cast<uint8_t>(c1 >> 8));
  const Frame g = decode_ok(v1);
  EXPECT_EQ(g.version, 1);
  EXPECT_EQ(g.seq, 4);
  Heartbeat back;
  ASSERT_TRUE(unpack(g, back));
  const auto m = describe(back);
  EXPECT_EQ(m.autopilot, "ArduPilot");
  EXPECT_EQ(m.mode, "GUIDED");
  EXPECT_TRUE(m.takes_setpoints);
  EXPECT_FALSE(m.armed);
}

TEST(MavlinkFrameParser, ResyncsAfterGarbageAndCorruptFrames) {
  Heartbeat hb;
  hb.type = 2;
  hb.autopilot = kMavAutopilotPx4;
  const Bytes a = encode({1, 1, 1}, hb);
  const Bytes b = encode({2, 1, 1}, LocalPositionNed{10, 1, 2, 3, 0, 0, 0});
  Bytes corrupt = encode({3, 1, 1}, hb);
  corrupt[12] ^= 0xFF;
  // Garbage, then a false v2 header claiming 200 bytes (a known message id:
  // the frame must be read whole before its checksum fails), a stray MAVLink 1
  // start byte, a corrupted frame, then two good ones: all inside the 212
  // bytes the false header claims.
  const Bytes garbage{0x00, 0x13, 0xFD, 0xC8, 0x00, 0x00, 0x00, 0x01, 0x01, 0x54, 0x00, 0x00, 0xFE, 0x33};
  const Bytes stream = cat({garbage, corrupt, a, b});

  FrameParser p;
  std::vector<Frame> frames;
  for (size_t i = 0; i < stream.size(); i += 7) {  // in pieces, as a serial port reads
    auto got = p.push(std::span(stream).subspan(i, std::min<size_t>(7, stream.size() - i)));
    frames.insert(frames.end(), got.begin(), got.end());
  }
  // The false 200-byte header holds the stream until 200 bytes are there; the
  // rest arrives, its checksum fails, and the search goes on behind it.
  auto tail = p.push(Bytes(250, 0x00));
  frames.insert(frames.end(), tail.begin(), tail.end());
  ASSERT_EQ(frames.size(), 2u);
  EXPECT_EQ(frames[0].seq, 1);
  EXPECT_EQ(frames[0].msgid, kMsgHeartbeat);
  EXPECT_EQ(frames[1].seq, 2);
  EXPECT_EQ(frames[1].msgid, kMsgLocalPositionNed);
  EXPECT_GE(p.stats().bad_checksum, 1u);
  EXPECT_GT(p.stats().garbage_bytes, 0u);
  EXPECT_EQ(p.buffered(), 0u);
}

TEST(MavlinkFrameParser, DatagramsSkipUnknownMessagesAndTruncatedTails) {
  Heartbeat hb;
  hb.type = 2;
  hb.autopilot = kMavAutopilotPx4;
  // An ATTITUDE (30) frame: unknown here, skipped whole (its CRC cannot be
  // checked) because a frame start follows it.
  Bytes attitude{0xFD, 28, 0, 0, 9, 1, 1, 30, 0, 0};
  for (int i = 0; i < 28; ++i) attitude.push_back(static_cast<uint8_t>(i == 5 ? 0xFD : i));
  attitude.push_back(0x12);
  attitude.push_back(0x34);
  const Bytes a = encode({1, 1, 1}, hb);
  const Bytes b = encode({2, 1, 1}, hb);
  FrameParser p;
  auto frames = p.push_datagram(cat({attitude, a, Bytes(b.begin(), b.end() - 3)}));
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 1);
  EXPECT_EQ(p.stats().unknown_messages, 1u);
  EXPECT_GE(p.stats().truncated, 1u);
  EXPECT_EQ(p.buffered(), 0u);  // nothing carried into the next datagram
  frames = p.push_datagram(b);
  ASSERT_EQ(frames.size(), 1u);
  EXPECT_EQ(frames[0].seq, 2);
}

TEST(VelocitySetpoint, EnuWorldToNed) {
  // East 1 m/s, north 2 m/s, up 0.5 m/s, turning left (CCW) 0.3 rad/s.
  const WorldVelocity v{1.0, 2.0, 0.5, 0.3};
  const auto l = velocity_setpoint(v, SetpointFrame::LocalNed, 0.0, {1, 1}, 77);
  EXPECT_EQ(l.coordinate_frame, kMavFrameLocalNed);
  EXPECT_EQ(l.type_mask, kTypeMaskVelocityYawRate);
  EXPECT_FLOAT_EQ(l.vx, 2.0f);   // north
  EXPECT_FLOAT_EQ(l.vy, 1.0f);   // east
  EXPECT_FLOAT_EQ(l.vz, -0.5f);  // down
  EXPECT_FLOAT_EQ(l.yaw_rate, -0.3f);  // clockwise-positive about down
  EXPECT_EQ(l.time_boot_ms, 77u);
  EXPECT_EQ(l.x, 0.0f);
  // Hover: zeros, none of them negative (-0.0f would go out as 00 00 00 80).
  const auto z = velocity_setpoint({}, SetpointFrame::LocalNed, 0.0, {1, 1}, 0);
  EXPECT_FALSE(std::signbit(z.vz));
  EXPECT_FALSE(std::signbit(z.yaw_rate));

  // Body frame: facing north (heading +90 deg from east), flying east = to the right.
  const double north = std::numbers::pi / 2;
  auto b = velocity_setpoint({1.0, 0, 0, 0}, SetpointFrame::BodyNed, north, {1, 1}, 0);
  EXPECT_EQ(b.coordinate_frame, kMavFrameBodyNed);
  EXPECT_NEAR(b.vx, 0.0f, 1e-6);  // forward
  EXPECT_NEAR(b.vy, 1.0f, 1e-6);  // right
  // Facing east, flying north = to the left.
  b = velocity_setpoint({0, 1.0, 0, 0}, SetpointFrame::BodyNed, 0.0, {1, 1}, 0);
  EXPECT_NEAR(b.vx, 0.0f, 1e-6);
  EXPECT_NEAR(b.vy, -1.0f, 1e-6);
  // Facing north-west, flying north-west = straight ahead.
  const double nw = 3 * std::numbers::pi / 4;
  b = velocity_setpoint({-1.0, 1.0, 0, 0}, SetpointFrame::BodyNed, nw, {1, 1}, 0);
  EXPECT_NEAR(b.vx, std::sqrt(2.0), 1e-6);
  EXPECT_NEAR(b.vy, 0.0, 1e-6);
}

TEST(AutopilotMode, NamesPx4AndArduPilotModes) {
  Heartbeat hb;
  hb.autopilot = kMavAutopilotPx4;
  hb.type = 2;
  hb.base_mode = kModeFlagCustomModeEnabled;
  hb.custom_mode = (3u << 16);
  auto m = describe(hb);
  EXPECT_EQ(summary(m), "PX4 disarmed POSCTL");
  EXPECT_FALSE(m.takes_setpoints);
  EXPECT_NE(handover_hint(m).find("OFFBOARD"), std::string::npos);
  hb.custom_mode = (4u << 16) | (3u << 24);
  EXPECT_EQ(describe(hb).mode, "AUTO.LOITER");
  hb.autopilot = kMavAutopilotArdupilotmega;
  hb.custom_mode = 5;
  hb.base_mode |= kModeFlagSafetyArmed;
  m = describe(hb);
  EXPECT_EQ(summary(m), "ArduPilot armed LOITER");
  EXPECT_NE(handover_hint(m).find("GUIDED"), std::string::npos);
  // A ground station's and a companion's heartbeats are not the autopilot's.
  Heartbeat gcs;
  gcs.type = kMavTypeGcs;
  gcs.autopilot = kMavAutopilotInvalid;
  EXPECT_FALSE(is_flight_controller(gcs));
  Heartbeat companion;
  companion.type = kMavTypeOnboardController;
  companion.autopilot = kMavAutopilotGeneric;
  EXPECT_FALSE(is_flight_controller(companion));
}

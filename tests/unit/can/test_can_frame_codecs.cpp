// Byte-exact vectors for the frame-level codecs: the CanFrame wire id, the
// cannelloni v2 UDP packet, and SocketCAN error frames. Every expected byte
// was computed by hand from the format descriptions.
#include <gtest/gtest.h>

#include "drivers/can/can_error_frame.hpp"
#include "drivers/can/cannelloni_codec.hpp"
#include "hal/can_frame.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using Bytes = std::vector<uint8_t>;

TEST(CanFrame, WireIdCarriesLinuxFlags) {
  auto f = hal::CanFrame::make(0x12345678, {}, true);
  f.rtr = true;
  EXPECT_EQ(f.wire_id(), 0xD2345678u);  // EFF 0x80000000 | RTR 0x40000000 | id
  hal::CanFrame g;
  g.set_wire_id(0xD2345678u);
  EXPECT_TRUE(g.extended);
  EXPECT_TRUE(g.rtr);
  EXPECT_FALSE(g.error);
  EXPECT_EQ(g.id, 0x12345678u);
  g.set_wire_id(0x20000040u);  // error frame, bus-off class
  EXPECT_TRUE(g.error);
  EXPECT_EQ(g.id, 0x040u);
}

TEST(CanFrame, ValidityAndText) {
  auto f = hal::CanFrame::make(0x123, {0x11, 0x22});
  EXPECT_TRUE(f.valid());
  EXPECT_EQ(hal::to_string(f), "123#1122");
  f.id = 0x800;  // 12 bits in an 11-bit frame
  EXPECT_FALSE(f.valid());
  hal::CanFrame fd;
  fd.fd = true;
  fd.len = 64;
  EXPECT_TRUE(fd.valid());
  fd.fd = false;
  EXPECT_FALSE(fd.valid());
}

TEST(Cannelloni, EncodesOneStandardFrame) {
  const auto f = hal::CanFrame::make(0x123, {0x11, 0x22, 0x33});
  const auto p = encode_cannelloni(std::span(&f, 1), 7);
  EXPECT_EQ(p, (Bytes{0x02, 0x00, 0x07, 0x00, 0x01, 0x00, 0x00, 0x01, 0x23, 0x03, 0x11, 0x22, 0x33}));
}

TEST(Cannelloni, EncodesExtendedRtrAndFdFrames) {
  std::vector<hal::CanFrame> fs(2);
  fs[0].id = 0x12345678;
  fs[0].extended = true;
  fs[0].rtr = true;
  fs[0].len = 4;  // requested length, no data on the wire
  fs[1].id = 0x100;
  fs[1].fd = true;
  fs[1].brs = true;
  fs[1].len = 12;
  for (int i = 0; i < 12; ++i) fs[1].data[i] = static_cast<uint8_t>(i);
  const auto p = encode_cannelloni(fs, 0xFF);
  Bytes want{0x02, 0x00, 0xFF, 0x00, 0x02,        // header, two frames
             0xD2, 0x34, 0x56, 0x78, 0x04,        // EFF|RTR id, len 4, no data
             0x00, 0x00, 0x01, 0x00, 0x8C, 0x01}; // id 0x100, FD flag | 12, flags BRS
  for (int i = 0; i < 12; ++i) want.push_back(static_cast<uint8_t>(i));
  EXPECT_EQ(p, want);
  const auto d = decode_cannelloni(p);
  ASSERT_TRUE(d.ok) << d.error;
  EXPECT_EQ(d.seq_no, 0xFF);
  ASSERT_EQ(d.frames.size(), 2u);
  EXPECT_EQ(d.frames[0], fs[0]);
  EXPECT_EQ(d.frames[1], fs[1]);
}

TEST(Cannelloni, DecodesAndRejects) {
  const Bytes good{0x02, 0x00, 0x01, 0x00, 0x01, 0x00, 0x00, 0x07, 0x05, 0x01, 0x7F};
  const auto d = decode_cannelloni(good);
  ASSERT_TRUE(d.ok);
  ASSERT_EQ(d.frames.size(), 1u);
  EXPECT_EQ(d.frames[0], hal::CanFrame::make(0x705, {0x7F}));
  EXPECT_FALSE(decode_cannelloni(Bytes{0x01, 0x00, 0x00, 0x00, 0x00}).ok);  // version 1
  EXPECT_FALSE(decode_cannelloni(Bytes{0x02, 0x01, 0x00, 0x00, 0x00}).ok);  // ACK op code
  EXPECT_FALSE(decode_cannelloni(Bytes{0x02, 0x00}).ok);
  const auto trunc = decode_cannelloni(Bytes{0x02, 0x00, 0x00, 0x00, 0x01, 0x00, 0x00, 0x01, 0x23, 0x08, 0x11});
  EXPECT_FALSE(trunc.ok);
  EXPECT_NE(trunc.error.find("truncated"), std::string::npos);
  const auto empty = decode_cannelloni(Bytes{0x02, 0x00, 0x09, 0x00, 0x00});
  EXPECT_TRUE(empty.ok);
  EXPECT_TRUE(empty.frames.empty());
}

TEST(Cannelloni, StopsAtThePacketSize) {
  std::vector<hal::CanFrame> fs(10, hal::CanFrame::make(0x1, {1, 2, 3, 4, 5, 6, 7, 8}));
  std::array<uint8_t, 5 + 13 * 3 + 5> buf{};
  std::size_t n = 0;
  const auto bytes = encode_cannelloni(fs, 0, buf, n);
  EXPECT_EQ(n, 3u);
  EXPECT_EQ(bytes, 5u + 13 * 3);
  EXPECT_EQ(buf[4], 3);
}

TEST(CanErrorFrame, ControllerPassiveWithCounters) {
  hal::CanFrame f;
  f.error = true;
  f.id = 0x204;  // CAN_ERR_CRTL | CAN_ERR_CNT
  f.len = 8;
  f.data = {0x00, 0x20, 0x00, 0x00, 0x00, 0x00, 0x80, 0x10};
  const auto r = parse_can_error_frame(f);
  ASSERT_TRUE(r.state.has_value());
  EXPECT_EQ(*r.state, hal::CanBusState::ErrorPassive);
  EXPECT_EQ(r.tx_error_counter, 128);
  EXPECT_EQ(r.rx_error_counter, 16);
  EXPECT_NE(r.text.find("tx-passive"), std::string::npos);
}

TEST(CanErrorFrame, BusOffRestartAndWarning) {
  hal::CanFrame f;
  f.error = true;
  f.len = 8;
  f.id = 0x040;
  auto r = parse_can_error_frame(f);
  EXPECT_TRUE(r.bus_off);
  EXPECT_EQ(*r.state, hal::CanBusState::BusOff);
  f.id = 0x100;
  r = parse_can_error_frame(f);
  EXPECT_TRUE(r.restarted);
  EXPECT_EQ(*r.state, hal::CanBusState::ErrorActive);
  f.id = 0x004;
  f.data[1] = 0x08;
  r = parse_can_error_frame(f);
  EXPECT_EQ(*r.state, hal::CanBusState::ErrorWarning);
  f.id = 0x020;
  r = parse_can_error_frame(f);
  EXPECT_TRUE(r.no_ack);
  EXPECT_FALSE(r.state.has_value());
}

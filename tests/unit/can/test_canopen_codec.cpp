// CiA 301 codec, byte for byte (node 5 throughout; vectors computed by hand
// from CiA 301: little-endian fields, command specifiers 0x2F/0x2B/0x23,
// 0x40, 0x43..0x4F, 0x60, 0x80).
#include <gtest/gtest.h>

#include "drivers/canopen/canopen_codec.hpp"

using namespace dvlc;
using namespace dvlc::drivers::canopen;
using Bytes = std::vector<uint8_t>;

namespace {
Bytes bytes(const hal::CanFrame& f) { return Bytes(f.data.begin(), f.data.begin() + f.len); }
}  // namespace

TEST(CanopenCodec, Nmt) {
  const auto f = encode_nmt(NmtCommand::Start, 5);
  EXPECT_EQ(f.id, 0x000u);
  EXPECT_EQ(bytes(f), (Bytes{0x01, 0x05}));
  EXPECT_EQ(bytes(encode_nmt(NmtCommand::ResetCommunication, 0)), (Bytes{0x82, 0x00}));
  EXPECT_EQ(bytes(encode_nmt(NmtCommand::EnterPreOperational, 127)), (Bytes{0x80, 0x7F}));
  const auto m = decode_nmt(f);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->command, NmtCommand::Start);
  EXPECT_EQ(m->node, 5);
  EXPECT_FALSE(decode_nmt(hal::CanFrame::make(0x000, {0x03, 0x05})));
}

TEST(CanopenCodec, HeartbeatAndSync) {
  const auto f = encode_heartbeat(5, NmtState::Operational);
  EXPECT_EQ(f.id, 0x705u);
  EXPECT_EQ(bytes(f), (Bytes{0x05}));
  EXPECT_EQ(bytes(encode_heartbeat(5, NmtState::PreOperational)), (Bytes{0x7F}));
  EXPECT_EQ(bytes(encode_heartbeat(5, NmtState::BootUp)), (Bytes{0x00}));
  const auto hb = decode_heartbeat(hal::CanFrame::make(0x77F, {0x04}));
  ASSERT_TRUE(hb);
  EXPECT_EQ(hb->node, 127);
  EXPECT_EQ(hb->state, NmtState::Stopped);
  const auto s = encode_sync();
  EXPECT_EQ(s.id, 0x080u);
  EXPECT_EQ(s.len, 0);
  EXPECT_TRUE(is_sync(s));
  EXPECT_EQ(bytes(encode_sync(3)), (Bytes{0x03}));
}

TEST(CanopenCodec, Emcy) {
  Emcy e;
  e.node = 5;
  e.error_code = 0x8130;
  e.error_register = 0x10;
  const auto f = encode_emcy(e);
  EXPECT_EQ(f.id, 0x085u);
  EXPECT_EQ(bytes(f), (Bytes{0x30, 0x81, 0x10, 0x00, 0x00, 0x00, 0x00, 0x00}));
  const auto d = decode_emcy(hal::CanFrame::make(0x08B, {0x10, 0x23, 0x01, 0xAA, 0, 0, 0, 0}));
  ASSERT_TRUE(d);
  EXPECT_EQ(d->node, 11);
  EXPECT_EQ(d->error_code, 0x2310);
  EXPECT_EQ(d->vendor[0], 0xAA);
  EXPECT_NE(emcy_text(0x8130).find("heartbeat"), std::string::npos);
  EXPECT_NE(emcy_text(0x2310).find("current"), std::string::npos);
}

TEST(CanopenCodec, SdoDownloadRequests) {
  auto f = encode_sdo_download_request(5, 0x6060, 0, 3, 1);
  EXPECT_EQ(f.id, 0x605u);
  EXPECT_EQ(bytes(f), (Bytes{0x2F, 0x60, 0x60, 0x00, 0x03, 0x00, 0x00, 0x00}));
  EXPECT_EQ(bytes(encode_sdo_download_request(5, 0x1017, 0, 100, 2)),
            (Bytes{0x2B, 0x17, 0x10, 0x00, 0x64, 0x00, 0x00, 0x00}));
  EXPECT_EQ(bytes(encode_sdo_download_request(5, 0x1400, 1, 0x80000205, 4)),
            (Bytes{0x23, 0x00, 0x14, 0x01, 0x05, 0x02, 0x00, 0x80}));
  EXPECT_EQ(bytes(encode_sdo_download_request(5, 0x607A, 0, 0xFFFFFC18, 4)),
            (Bytes{0x23, 0x7A, 0x60, 0x00, 0x18, 0xFC, 0xFF, 0xFF}));
  const auto m = decode_sdo(f);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->kind, SdoKind::DownloadRequest);
  EXPECT_EQ(m->node, 5);
  EXPECT_EQ(m->index, 0x6060);
  EXPECT_EQ(m->size, 1);
  EXPECT_EQ(m->value, 3u);
  EXPECT_FALSE(m->from_server);
}

TEST(CanopenCodec, SdoResponsesUploadAndAbort) {
  const auto rsp = encode_sdo_download_response(5, 0x6060, 0);
  EXPECT_EQ(rsp.id, 0x585u);
  EXPECT_EQ(bytes(rsp), (Bytes{0x60, 0x60, 0x60, 0x00, 0x00, 0x00, 0x00, 0x00}));
  const auto up = encode_sdo_upload_request(5, 0x6041, 0);
  EXPECT_EQ(up.id, 0x605u);
  EXPECT_EQ(bytes(up), (Bytes{0x40, 0x41, 0x60, 0x00, 0x00, 0x00, 0x00, 0x00}));
  const auto ur = encode_sdo_upload_response(5, 0x6041, 0, 0x0237, 2);
  EXPECT_EQ(bytes(ur), (Bytes{0x4B, 0x41, 0x60, 0x00, 0x37, 0x02, 0x00, 0x00}));
  EXPECT_EQ(bytes(encode_sdo_upload_response(5, 0x1001, 0, 0x01, 1)),
            (Bytes{0x4F, 0x01, 0x10, 0x00, 0x01, 0x00, 0x00, 0x00}));
  EXPECT_EQ(bytes(encode_sdo_upload_response(5, 0x1000, 0, 0x00020192, 4)),
            (Bytes{0x43, 0x00, 0x10, 0x00, 0x92, 0x01, 0x02, 0x00}));
  const auto ab = encode_sdo_abort(5, 0x6060, 0, sdo_abort::kInvalidValue, true);
  EXPECT_EQ(ab.id, 0x585u);
  EXPECT_EQ(bytes(ab), (Bytes{0x80, 0x60, 0x60, 0x00, 0x30, 0x00, 0x09, 0x06}));
  auto m = decode_sdo(ur);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->kind, SdoKind::UploadResponse);
  EXPECT_EQ(m->value, 0x0237u);
  EXPECT_EQ(m->size, 2);
  EXPECT_TRUE(m->from_server);
  m = decode_sdo(ab);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->kind, SdoKind::Abort);
  EXPECT_EQ(m->value, 0x06090030u);
  m = decode_sdo(rsp);
  ASSERT_TRUE(m);
  EXPECT_EQ(m->kind, SdoKind::DownloadResponse);
  // Segmented initiate (e = 0) is not expedited: unsupported.
  EXPECT_FALSE(decode_sdo(hal::CanFrame::make(0x605, {0x21, 0x00, 0x20, 0x00, 0x10, 0, 0, 0})));
  EXPECT_FALSE(decode_sdo(hal::CanFrame::make(0x705, {0x05})));
}

TEST(CanopenCodec, AbortCodesAreReadable) {
  EXPECT_EQ(sdo_abort_text(0x06020000), "0x06020000 object does not exist in the object dictionary");
  EXPECT_EQ(sdo_abort_text(0x05040000), "0x05040000 SDO protocol timed out");
  EXPECT_EQ(sdo_abort_text(0x06010002), "0x06010002 attempt to write a read-only object");
  EXPECT_NE(sdo_abort_text(0x08000022).find("present device state"), std::string::npos);
  EXPECT_NE(sdo_abort_text(0x12345678).find("unknown"), std::string::npos);
}

TEST(CanopenCodec, PdoPackAndUnpack) {
  const PdoMapping rpdo{{0x6040, 0, 16}, {0x60FF, 0, 32}};
  const uint32_t v[2] = {0x000F, static_cast<uint32_t>(-1000)};
  const auto f = encode_pdo(0x205, rpdo, v);
  ASSERT_TRUE(f);
  EXPECT_EQ(f->id, 0x205u);
  EXPECT_EQ(bytes(*f), (Bytes{0x0F, 0x00, 0x18, 0xFC, 0xFF, 0xFF}));
  const PdoMapping tpdo{{0x6041, 0, 16}, {0x6064, 0, 32}};
  const auto d = decode_pdo(hal::CanFrame::make(0x185, {0x37, 0x06, 0x45, 0x23, 0x01, 0x00}), tpdo);
  ASSERT_TRUE(d);
  EXPECT_EQ((*d)[0], 0x0637u);
  EXPECT_EQ((*d)[1], 0x00012345u);
  EXPECT_FALSE(decode_pdo(hal::CanFrame::make(0x185, {0x37, 0x06}), tpdo));
  EXPECT_EQ((PdoEntry{0x6040, 0, 16}.mapping_value()), 0x60400010u);
  EXPECT_EQ(PdoEntry::from_mapping_value(0x606C0020).index, 0x606C);
  EXPECT_EQ(pdo_length({{0x1, 0, 32}, {0x2, 0, 32}, {0x3, 0, 8}}), 0u);  // 72 bits: too long
  EXPECT_EQ(sign_extend(0xFC18, 16), -1000);
  EXPECT_EQ(sign_extend(0xFFFFFC18, 32), -1000);
  EXPECT_EQ(sign_extend(0x7F, 8), 127);
}

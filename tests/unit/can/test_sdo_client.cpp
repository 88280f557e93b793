// SDO client over a memory bus, against a scripted server: success,
// server aborts with readable text, timeouts (with the client's own abort).
#include <gtest/gtest.h>

#include "drivers/can/memory_can_bus.hpp"
#include "drivers/canopen/sdo_client.hpp"
#include "hal/manual_clock.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace dvlc::drivers::canopen;
using namespace std::chrono_literals;

namespace {
struct SdoFixture : ::testing::Test {
  hal::ManualClock clock;
  MemoryCanBus client_bus{"sdo_test", clock};
  MemoryCanBus server_bus{"sdo_test", clock};
  SdoClient sdo{client_bus, 100ms, 1ms};

  std::optional<SdoMessage> next_request() {
    hal::CanFrame f;
    if (server_bus.receive(f, 0ns) != hal::IoResult::Ok) return std::nullopt;
    return decode_sdo(f);
  }
  void deliver_responses() {
    hal::CanFrame f;
    while (client_bus.receive(f, 0ns) == hal::IoResult::Ok) sdo.handle(f, clock.now());
  }
};
}  // namespace

TEST_F(SdoFixture, WriteThenReadSucceed) {
  std::vector<SdoResult> results;
  sdo.write(5, 0x6060, 0, 3, 1, [&](const SdoResult& r) { results.push_back(r); });
  sdo.read(5, 0x6041, 0, [&](const SdoResult& r) { results.push_back(r); });
  sdo.poll(clock.now());
  auto req = next_request();
  ASSERT_TRUE(req);
  EXPECT_EQ(req->kind, SdoKind::DownloadRequest);
  EXPECT_FALSE(next_request()) << "only one transfer in flight per node";
  server_bus.send(encode_sdo_download_response(5, 0x6060, 0), 0ns);
  deliver_responses();
  ASSERT_EQ(results.size(), 1u);
  EXPECT_TRUE(results[0].ok);
  req = next_request();  // the read went out right after the answer
  ASSERT_TRUE(req);
  EXPECT_EQ(req->kind, SdoKind::UploadRequest);
  server_bus.send(encode_sdo_upload_response(5, 0x6041, 0, 0x0237, 2), 0ns);
  deliver_responses();
  ASSERT_EQ(results.size(), 2u);
  EXPECT_TRUE(results[1].ok);
  EXPECT_EQ(results[1].value, 0x0237u);
  EXPECT_TRUE(sdo.idle(5));
}

TEST_F(SdoFixture, ServerAbortBecomesReadableError) {
  SdoResult got;
  sdo.write(5, 0x6060, 0, 9, 1, [&](const SdoResult& r) { got = r; });
  sdo.poll(clock.now());
  ASSERT_TRUE(next_request());
  server_bus.send(encode_sdo_abort(5, 0x6060, 0, sdo_abort::kInvalidValue, true), 0ns);
  deliver_responses();
  EXPECT_FALSE(got.ok);
  EXPECT_EQ(got.abort_code, 0x06090030u);
  EXPECT_EQ(got.error, "node 5 SDO write 0x6060:00: aborted by the drive: 0x06090030 invalid value for parameter");
  EXPECT_EQ(sdo.stats().aborted, 1u);
}

TEST_F(SdoFixture, TimeoutAbortsAndMovesOn) {
  std::vector<SdoResult> results;
  sdo.read(7, 0x1000, 0, [&](const SdoResult& r) { results.push_back(r); });
  sdo.read(7, 0x1018, 1, [&](const SdoResult& r) { results.push_back(r); });
  sdo.poll(clock.now());
  ASSERT_TRUE(next_request());
  clock.advance(99ms);
  sdo.poll(clock.now());
  EXPECT_TRUE(results.empty());
  clock.advance(1ms);
  sdo.poll(clock.now());
  ASSERT_EQ(results.size(), 1u);
  EXPECT_FALSE(results[0].ok);
  EXPECT_EQ(results[0].abort_code, sdo_abort::kTimeout);
  EXPECT_NE(results[0].error.find("node 7 SDO read 0x1000:00: no answer within 100 ms"), std::string::npos);
  // The client told the server it gave up, then started the next transfer.
  auto abort = next_request();
  ASSERT_TRUE(abort);
  EXPECT_EQ(abort->kind, SdoKind::Abort);
  EXPECT_EQ(abort->value, 0x05040000u);
  auto req = next_request();
  ASSERT_TRUE(req);
  EXPECT_EQ(req->index, 0x1018);
  EXPECT_EQ(sdo.stats().timeouts, 1u);
}

TEST_F(SdoFixture, StaleAnswerIsIgnored) {
  SdoResult got;
  bool done = false;
  sdo.read(5, 0x6064, 0, [&](const SdoResult& r) { got = r, done = true; });
  sdo.poll(clock.now());
  next_request();
  server_bus.send(encode_sdo_upload_response(5, 0x606C, 0, 1, 4), 0ns);  // other object
  deliver_responses();
  EXPECT_FALSE(done);
  server_bus.send(encode_sdo_upload_response(5, 0x6064, 0, 42, 4), 0ns);
  deliver_responses();
  EXPECT_TRUE(done);
  EXPECT_EQ(got.value, 42u);
}

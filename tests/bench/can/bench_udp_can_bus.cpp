// Benchmark of the udp: CAN bus on loopback between two processes (fork):
// the child sends, the parent receives.
//   1. throughput: the child sends kThroughputFrames as fast as the bus
//      takes them; the parent counts frames/s and losses.
//   2. latency: the child sends kLatencyFrames paced at kLatencyRate, each
//      carrying its CLOCK_MONOTONIC send time; the parent computes the
//      one-way latency (p50, p99, max).
// Targets: >= 20,000 frames/s, p99 < 1 ms. Exit 1 when a target is missed.
// Both processes ask for SCHED_FIFO (as dvlcd's CAN I/O would on a robot)
// and fall back to the normal scheduler when not permitted; --no-rt keeps
// the normal scheduler. The policy used is printed with the figures.
#include <sched.h>
#include <sys/wait.h>
#include <time.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "drivers/can/open_can_bus.hpp"
#include "drivers/can/steady_clock.hpp"

using namespace dvlc;
using namespace dvlc::drivers;
using namespace std::chrono_literals;

namespace {
constexpr int kThroughputFrames = 200000;
constexpr int kLatencyFrames = 20000;
constexpr double kLatencyRate = 20000.0;  // frames/s
constexpr uint32_t kDataId = 0x181, kLatencyId = 0x182, kEndId = 0x7FF;
constexpr double kTargetRate = 20000.0;
constexpr double kTargetP99Ms = 1.0;

void put64(hal::CanFrame& f, uint64_t v) {
  f.len = 8;
  for (int i = 0; i < 8; ++i) f.data[i] = static_cast<uint8_t>(v >> (8 * i));
}
uint64_t get64(const hal::CanFrame& f) {
  uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= uint64_t(f.data[i]) << (8 * i);
  return v;
}

int run_sender(const std::string& uri) {
  SteadyClock clock;
  auto bus = open_can_bus(uri, clock);
  if (!bus) {
    std::fprintf(stderr, "sender: %s\n", bus.status.message.c_str());
    return 2;
  }
  usleep(200000);  // the receiver is listening already; let the scheduler settle
  hal::CanFrame f;
  f.id = kDataId;
  for (int i = 0; i < kThroughputFrames; ++i) {
    put64(f, static_cast<uint64_t>(i));
    while (bus.bus->send(f, 1ms) == hal::IoResult::WouldBlock) {
    }
  }
  f.id = kEndId;
  for (int i = 0; i < 5; ++i) bus.bus->send(f, 1ms), usleep(20000);
  usleep(300000);
  f.id = kLatencyId;
  const int64_t period = static_cast<int64_t>(1e9 / kLatencyRate);
  int64_t next = monotonic_ns();
  for (int i = 0; i < kLatencyFrames; ++i) {
    // Sleep to the slot (no busy wait: the two processes share the cores).
    timespec ts{static_cast<time_t>(next / 1000000000), static_cast<long>(next % 1000000000)};
    while (clock_nanosleep(CLOCK_MONOTONIC, TIMER_ABSTIME, &ts, nullptr) != 0) {
    }
    put64(f, static_cast<uint64_t>(monotonic_ns()));
    bus.bus->send(f, 1ms);
    next += period;
  }
  f.id = kEndId;
  for (int i = 0; i < 5; ++i) bus.bus->send(f, 1ms), usleep(20000);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  bool rt = true;
  std::string uri = "udp:239.255.79.1:" + std::to_string(26000 + getpid() % 20000);
  for (int i = 1; i < argc; ++i) {
    if (std::strcmp(argv[i], "--no-rt") == 0) rt = false;
    else uri = argv[i];
  }
  const char* policy = "SCHED_OTHER";
  if (rt) {
    sched_param sp{};
    sp.sched_priority = 10;
    if (sched_setscheduler(0, SCHED_FIFO, &sp) == 0) policy = "SCHED_FIFO 10";  // inherited by the child
  }
  SteadyClock clock;
  auto bus = open_can_bus(uri, clock);
  if (!bus) {
    std::fprintf(stderr, "receiver: %s\n", bus.status.message.c_str());
    return 2;
  }
  std::fflush(stdout);
  const pid_t child = fork();
  if (child == 0) _exit(run_sender(uri));

  // 1. throughput
  hal::CanFrame f;
  int received = 0;
  int64_t first = 0, last = 0;
  for (;;) {
    const auto r = bus.bus->receive(f, 3s);
    if (r != hal::IoResult::Ok) break;
    if (f.id == kEndId) break;
    if (f.id != kDataId) continue;
    last = monotonic_ns();
    if (received++ == 0) first = last;
  }
  const double secs = (last - first) / 1e9;
  const double rate = secs > 0 ? (received - 1) / secs : 0;
  // 2. latency
  std::vector<double> lat_us;
  lat_us.reserve(kLatencyFrames);
  for (;;) {
    const auto r = bus.bus->receive(f, 3s);
    if (r != hal::IoResult::Ok) break;
    if (f.id == kEndId && !lat_us.empty()) break;
    if (f.id != kLatencyId) continue;
    lat_us.push_back((monotonic_ns() - static_cast<int64_t>(get64(f))) / 1e3);
  }
  int status = 0;
  waitpid(child, &status, 0);
  std::sort(lat_us.begin(), lat_us.end());
  auto pct = [&](double p) {
    return lat_us.empty() ? 0.0 : lat_us[std::min(lat_us.size() - 1, static_cast<std::size_t>(p * lat_us.size()))];
  };
  const double p99_ms = pct(0.99) / 1000.0;
  std::printf("udp CAN bus %s, two processes on loopback, cannelloni v2, one frame per datagram, %s\n", uri.c_str(),
              policy);
  std::printf("  throughput: %d of %d frames in %.3f s = %.0f frames/s (lost %d)  [target >= %.0f]\n", received,
              kThroughputFrames, secs, rate, kThroughputFrames - received, kTargetRate);
  std::printf("  latency at %.0f frames/s: %zu of %d frames, p50 %.1f us, p99 %.1f us, p99.9 %.1f us, max %.1f us"
              "  [target p99 < %.1f ms]\n",
              kLatencyRate, lat_us.size(), kLatencyFrames, pct(0.5), pct(0.99), pct(0.999),
              lat_us.empty() ? 0.0 : lat_us.back(), kTargetP99Ms);
  std::printf("  receiver: %s\n", bus.bus->status().c_str());
  const bool ok = rate >= kTargetRate && !lat_us.empty() && p99_ms < kTargetP99Ms && WIFEXITED(status) &&
                  WEXITSTATUS(status) == 0;
  std::printf("  %s\n", ok ? "targets met" : "TARGET MISSED");
  return ok ? 0 : 1;
}

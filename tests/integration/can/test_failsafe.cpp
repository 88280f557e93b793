// The failsafe: the CANopen master in one process, the simulated wheel
// drives in another, on the UDP bus. SIGKILL the master while the wheels
// turn; the drives must bring the wheels to 0 within 400 ms of the kill
// (heartbeat consumer 300 ms / RPDO deadline 250 ms, then the quick-stop
// ramp). The measured stop time is printed.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <string>
#include <thread>

#include "drivers/can/steady_clock.hpp"

namespace {

struct Child {
  pid_t pid = -1;
  int in = -1;   // write end of its stdin
  int out = -1;  // read end of its stdout
  std::string buffered;

  static Child spawn(const std::vector<std::string>& args) {
    int to[2], from[2];
    EXPECT_EQ(pipe(to), 0);
    EXPECT_EQ(pipe(from), 0);
    Child c;
    c.pid = fork();
    if (c.pid == 0) {
      dup2(to[0], 0);
      dup2(from[1], 1);
      close(to[1]);
      close(from[0]);
      std::vector<char*> argv;
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(argv[0], argv.data());
      _exit(127);
    }
    close(to[0]);
    close(from[1]);
    c.in = to[1];
    c.out = from[0];
    return c;
  }

  // The next line that starts with `prefix`, within `timeout_ms`.
  std::string wait_line(const std::string& prefix, int timeout_ms) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    for (;;) {
      for (auto nl = buffered.find('\n'); nl != std::string::npos; nl = buffered.find('\n')) {
        std::string line = buffered.substr(0, nl);
        buffered.erase(0, nl + 1);
        std::printf("  [%d] %s\n", pid, line.c_str());
        if (line.rfind(prefix, 0) == 0) return line;
      }
      const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - std::chrono::steady_clock::now());
      if (left.count() <= 0) return {};
      pollfd p{out, POLLIN, 0};
      if (poll(&p, 1, static_cast<int>(left.count())) <= 0) return {};
      char buf[512];
      const ssize_t n = read(out, buf, sizeof buf);
      if (n <= 0) return {};
      buffered.append(buf, static_cast<std::size_t>(n));
    }
  }

  void kill_and_reap() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
      pid = -1;
    }
    if (in >= 0) close(in);
    if (out >= 0) close(out);
    in = out = -1;
  }
};

}  // namespace

TEST(Failsafe, WheelsStopWithin400msAfterTheMasterIsKilled) {
  const std::string uri = "udp:239.255.78.1:" + std::to_string(23000 + getpid() % 20000);
  const std::string speed = "0.5";
  Child drives = Child::spawn({CAN_FAILSAFE_DRIVES, uri, speed});
  Child master = Child::spawn({CAN_FAILSAFE_MASTER, uri, speed});
  ASSERT_FALSE(master.wait_line("ENABLED", 5000).empty()) << "master never enabled the drives";
  ASSERT_FALSE(drives.wait_line("TURNING", 5000).empty()) << "wheels never reached the commanded speed";
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // steady motion

  const int64_t kill_ns = dvlc::drivers::monotonic_ns();
  ASSERT_EQ(kill(master.pid, SIGKILL), 0);
  const std::string msg = std::to_string(kill_ns) + "\n";
  ASSERT_EQ(write(drives.in, msg.data(), msg.size()), static_cast<ssize_t>(msg.size()));
  const std::string stop = drives.wait_line("STOP_TIME_MS", 5000);
  drives.wait_line("REASON", 500);
  master.kill_and_reap();
  drives.kill_and_reap();
  ASSERT_FALSE(stop.empty()) << "the wheels did not stop";
  const double ms = std::stod(stop.substr(std::string("STOP_TIME_MS ").size()));
  std::printf("failsafe: wheels at 0 %.1f ms after SIGKILL of the master (limit 400 ms)\n", ms);
  RecordProperty("stop_time_ms", std::to_string(ms));
  if (FILE* out = std::fopen(CAN_FAILSAFE_REPORT, "w")) {  // for make test, which hides passing output
    std::fprintf(out, "failsafe stop time %.1f ms after SIGKILL of the master (limit 400 ms)\n", ms);
    std::fclose(out);
  }
  EXPECT_LT(ms, 400.0);
  EXPECT_GT(ms, 100.0) << "stopped too early: not the failsafe";
}

// dvlc-world as systemd runs it (Type=notify, WatchdogSec=): NOTIFY_SOCKET
// bound by the test, WATCHDOG_USEC set. READY=1 once its simulator link is
// up, watchdog pings from its main loop while it waits for robots, STOPPING=1
// and exit code 2 when none came.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include "tests/unit/daemon/notify_listener.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

#ifndef DVLC_WORLD_BINARY
#error "DVLC_WORLD_BINARY must be defined by CMake"
#endif

TEST(DvlcWorldProcess, ReadyAndWatchdogPingsWhileWaitingForRobots) {
  dvlc::test::NotifyListener sd("@dvlc-world-proc-" + std::to_string(::getpid()));
  ASSERT_TRUE(sd.ok());
  const std::string domain = std::to_string(150 + ::getpid() % 70);  // no other test's world on it
  const std::string cyclone = fs::absolute("config/cyclonedds.xml").string();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("NOTIFY_SOCKET", sd.name().c_str(), 1);
    ::setenv("WATCHDOG_USEC", "400000", 1);
    const int null = ::open("/dev/null", O_WRONLY);
    ::dup2(null, 1);
    ::dup2(null, 2);
    ::execl(DVLC_WORLD_BINARY, DVLC_WORLD_BINARY, "--scenario", "home", "--connect-timeout", "3", "--sim-domain",
            domain.c_str(), "--cyclonedds", cyclone.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ASSERT_GT(pid, 0);
  std::vector<std::string> seen;
  bool ready = false, stopping = false;
  int pings_after_ready = 0;
  const auto end = std::chrono::steady_clock::now() + 15s;
  int status = 0;
  bool exited = false;
  while (std::chrono::steady_clock::now() < end && !exited) {
    for (auto& m : sd.drain(50ms)) {
      seen.push_back(m);
      if (m.find("READY=1") != std::string::npos) ready = true;
      if (ready && m.find("WATCHDOG=1") != std::string::npos) ++pings_after_ready;
      if (m.find("STOPPING=1") != std::string::npos) stopping = true;
    }
    exited = ::waitpid(pid, &status, WNOHANG) == pid;
  }
  if (!exited) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
  }
  std::string all;
  for (const auto& m : seen) all += m + " | ";
  EXPECT_TRUE(ready) << all;
  // 3 s of waiting with pings every 0.2 s.
  EXPECT_GE(pings_after_ready, 5) << all;
  EXPECT_TRUE(stopping) << all;
  ASSERT_TRUE(exited);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << "no robot connected";
}

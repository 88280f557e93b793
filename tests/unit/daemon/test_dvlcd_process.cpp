// dvlcd as a process, as systemd runs it: NOTIFY_SOCKET bound by the test,
// WATCHDOG_USEC set, SIGTERM to stop. Checks READY=1, watchdog pings,
// STOPPING=1, exit code 0, and that the saved state is read back after a restart.
#include <gtest/gtest.h>
#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "tests/unit/daemon/notify_listener.hpp"

namespace fs = std::filesystem;
using namespace std::chrono_literals;

#ifndef DVLCD_BINARY
#error "DVLCD_BINARY must be defined by CMake"
#endif

namespace {

pid_t spawn(const std::vector<std::string>& args, const std::vector<std::string>& env, const fs::path& log) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    for (const auto& e : env) ::putenv(const_cast<char*>(e.c_str()));
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(fd, 1);
    ::dup2(fd, 2);
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

int wait_exit(pid_t pid, std::chrono::seconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  int status = 0;
  while (std::chrono::steady_clock::now() < end) {
    if (::waitpid(pid, &status, WNOHANG) == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(10ms);
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

bool wait_for(dvlc::test::NotifyListener& sd, const std::string& prefix, std::vector<std::string>& seen,
              std::chrono::milliseconds limit) {
  const auto end = std::chrono::steady_clock::now() + limit;
  while (std::chrono::steady_clock::now() < end) {
    for (auto& m : sd.drain(50ms)) {
      seen.push_back(m);
      if (m.rfind(prefix, 0) == 0) return true;
    }
  }
  return false;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

}  // namespace

TEST(DvlcdProcess, ReadyWatchdogSigtermAndStateAcrossRestart) {
  const fs::path dir = fs::temp_directory_path() / ("dvlcd_proc_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const std::string config = fs::absolute("config/robots/drone1_sim.yaml").string();
  for (int start = 1; start <= 2; ++start) {
    dvlc::test::NotifyListener sd("@dvlcd-proc-" + std::to_string(::getpid()) + "-" + std::to_string(start));
    ASSERT_TRUE(sd.ok());
    const fs::path log = dir / ("dvlcd" + std::to_string(start) + ".log");
    const pid_t pid = spawn({DVLCD_BINARY, "--config", config},
                            {"NOTIFY_SOCKET=" + sd.name(), "WATCHDOG_USEC=400000", "STATE_DIRECTORY=" + dir.string()},
                            log);
    std::vector<std::string> seen;
    ASSERT_TRUE(wait_for(sd, "READY=1", seen, 10000ms)) << slurp(log);
    ASSERT_TRUE(wait_for(sd, "WATCHDOG=1", seen, 2000ms)) << slurp(log);
    ASSERT_TRUE(wait_for(sd, "WATCHDOG=1", seen, 2000ms)) << slurp(log);
    ::kill(pid, SIGTERM);
    EXPECT_TRUE(wait_for(sd, "STOPPING=1", seen, 5000ms)) << slurp(log);
    EXPECT_EQ(wait_exit(pid, std::chrono::seconds(10)), 0) << slurp(log);
    const std::string text = slurp(log);
    EXPECT_NE(text.find("unconfigured -> inactive"), std::string::npos) << text;
    EXPECT_NE(text.find("inactive -> active"), std::string::npos) << text;
    EXPECT_NE(text.find("quick stop"), std::string::npos) << text;
    EXPECT_NE(text.find("active -> finalized (shutdown): SIGTERM"), std::string::npos) << text;
    if (start == 2) {
      EXPECT_NE(text.find("restored history"), std::string::npos) << text;
    }
    const auto doc = nlohmann::json::parse(slurp(dir / "drone1" / "history.json"));
    EXPECT_EQ(doc["history"]["starts"], start);
    EXPECT_TRUE(fs::exists(dir / "drone1" / "map.bin"));
  }
  fs::remove_all(dir);
}

TEST(DvlcdProcess, InvalidConfigExitsWithExConfig) {
  const fs::path bad = fs::temp_directory_path() / ("dvlcd_bad_" + std::to_string(::getpid()) + ".yaml");
  std::ofstream(bad) << "id: 0\nhal: simulator\n";
  const fs::path log = bad.string() + ".log";
  const pid_t pid = spawn({DVLCD_BINARY, "--config", bad.string()}, {}, log);
  EXPECT_EQ(wait_exit(pid, std::chrono::seconds(10)), 78);
  EXPECT_NE(slurp(log).find(":2: hal:"), std::string::npos) << slurp(log);
  fs::remove(bad);
  fs::remove(log);
}

// A manipulator whose CAN drives never answer (no world steps them): the
// control loop runs, but the watchdog's can_rx check goes stale, so the pings
// stop and STATUS= names the check. (hal: sim allows 5 s without frames.)
TEST(DvlcdProcess, WatchdogStopsWhenNoCanFramesComeIn) {
  const fs::path dir = fs::temp_directory_path() / ("dvlcd_canrx_" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  // The shipped file with absolute paths and a bus of its own (no other test's drives on it).
  std::string yaml = slurp("config/robots/manipulator2_sim.yaml");
  auto replace = [&](const std::string& from, const std::string& to) {
    const auto at = yaml.find(from);
    ASSERT_NE(at, std::string::npos) << from;
    yaml.replace(at, from.size(), to);
  };
  const std::string cfg_dir = fs::absolute("config").string();
  replace("file: ../team.yaml", "file: " + cfg_dir + "/team.yaml");
  replace("cyclonedds_config: ../cyclonedds.xml", "cyclonedds_config: " + cfg_dir + "/cyclonedds.xml");
  replace("prompts_dir: ../../prompts", "prompts_dir: " + fs::absolute("prompts").string());
  replace("udp:239.0.0.2:20002", "udp:239.0.0.2:" + std::to_string(21000 + ::getpid() % 4000));
  replace("dds_domain: 0", "dds_domain: " + std::to_string(40 + ::getpid() % 50));
  if (HasFatalFailure()) return;
  const fs::path config = dir / "manipulator2_sim.yaml";
  std::ofstream(config) << yaml;

  dvlc::test::NotifyListener sd("@dvlcd-canrx-" + std::to_string(::getpid()));
  ASSERT_TRUE(sd.ok());
  const fs::path log = dir / "dvlcd.log";
  const pid_t pid = spawn({DVLCD_BINARY, "--config", config.string()},
                          {"NOTIFY_SOCKET=" + sd.name(), "WATCHDOG_USEC=400000", "STATE_DIRECTORY=" + dir.string()},
                          log);
  std::vector<std::string> seen;
  ASSERT_TRUE(wait_for(sd, "READY=1", seen, 10000ms)) << slurp(log);
  // Pings while the check is young, then a STATUS naming can_rx.
  std::vector<std::string> status;
  const auto end = std::chrono::steady_clock::now() + 9s;
  bool stale = false;
  while (!stale && std::chrono::steady_clock::now() < end)
    for (auto& m : sd.drain(50ms)) {
      seen.push_back(m);
      if (m.rfind("STATUS=", 0) == 0 && m.find("can_rx") != std::string::npos) stale = true;
    }
  EXPECT_TRUE(stale) << slurp(log);
  int pings_after = 0;
  const auto quiet_end = std::chrono::steady_clock::now() + 1500ms;
  while (std::chrono::steady_clock::now() < quiet_end)
    for (auto& m : sd.drain(50ms)) pings_after += m.find("WATCHDOG=1") != std::string::npos;
  EXPECT_EQ(pings_after, 0) << "pinged with the CAN receive path stale";
  ::kill(pid, SIGTERM);
  EXPECT_EQ(wait_exit(pid, std::chrono::seconds(10)), 0) << slurp(log);
  EXPECT_NE(slurp(log).find("watchdog also checks the CAN receive path"), std::string::npos) << slurp(log);
  fs::remove_all(dir);
}

// The daemon lifecycle (ros2_control's hardware states) and the state store.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "onboard/daemon/lifecycle.hpp"
#include "onboard/daemon/state_store.hpp"

using namespace dvlc;
using namespace dvlc::onboard;
namespace fs = std::filesystem;

namespace {

struct Rig {
  std::vector<std::string> calls;
  bool fail_configure = false, fail_activate = false;
  bool drives_enabled = false;
  LifecycleHooks hooks() {
    LifecycleHooks h;
    h.on_configure = [this] {
      calls.push_back("configure");
      return fail_configure ? SetupStatus::failure("CAN bus can0 is down: ip link set can0 up type can bitrate 1000000")
                            : SetupStatus::success();
    };
    h.on_activate = [this] {
      calls.push_back("activate");
      if (fail_activate) return SetupStatus::failure("drive 11 did not enable within 1 s");
      drives_enabled = true;
      return SetupStatus::success();
    };
    h.on_deactivate = [this] {
      calls.push_back("deactivate");
      drives_enabled = false;
    };
    h.on_cleanup = [this] { calls.push_back("cleanup"); };
    h.on_quick_stop = [this] {
      calls.push_back("quick_stop");
      drives_enabled = false;
    };
    h.on_shutdown = [this](const std::string& r) { calls.push_back("shutdown:" + r); };
    return h;
  }
};

fs::path temp_dir(const std::string& name) {
  auto d = fs::temp_directory_path() / (name + "_" + std::to_string(::getpid()));
  fs::remove_all(d);
  return d;
}

}  // namespace

TEST(Lifecycle, NormalPathAndBack) {
  Rig rig;
  Lifecycle lc(rig.hooks());
  EXPECT_EQ(lc.state(), LifecycleState::Unconfigured);
  EXPECT_FALSE(lc.activate());  // not from unconfigured
  EXPECT_TRUE(rig.calls.empty());
  EXPECT_TRUE(lc.configure());
  EXPECT_EQ(lc.state(), LifecycleState::Inactive);
  EXPECT_FALSE(lc.motion_allowed());
  EXPECT_TRUE(lc.activate());
  EXPECT_EQ(lc.state(), LifecycleState::Active);
  EXPECT_TRUE(lc.motion_allowed());
  EXPECT_TRUE(rig.drives_enabled);
  EXPECT_TRUE(lc.deactivate());
  EXPECT_FALSE(rig.drives_enabled);
  EXPECT_TRUE(lc.cleanup());
  EXPECT_EQ(lc.state(), LifecycleState::Unconfigured);
  EXPECT_EQ(rig.calls, (std::vector<std::string>{"configure", "activate", "deactivate", "cleanup"}));
  ASSERT_EQ(lc.history().size(), 4u);
  EXPECT_EQ(lc.history()[1].label, "activate");
  EXPECT_EQ(lc.history()[1].from, LifecycleState::Inactive);
  EXPECT_EQ(lc.history()[1].to, LifecycleState::Active);
}

TEST(Lifecycle, FailedHooksKeepTheState) {
  Rig rig;
  rig.fail_configure = true;
  Lifecycle lc(rig.hooks());
  EXPECT_FALSE(lc.configure());
  EXPECT_EQ(lc.state(), LifecycleState::Unconfigured);
  ASSERT_EQ(lc.history().size(), 1u);
  EXPECT_FALSE(lc.history()[0].ok);
  EXPECT_NE(lc.history()[0].message.find("can0"), std::string::npos);
  rig.fail_configure = false;
  rig.fail_activate = true;
  EXPECT_TRUE(lc.configure());
  EXPECT_FALSE(lc.activate());
  EXPECT_EQ(lc.state(), LifecycleState::Inactive);
  EXPECT_FALSE(rig.drives_enabled);
}

TEST(Lifecycle, ShutdownFromActiveQuickStopsFirst) {
  Rig rig;
  Lifecycle lc(rig.hooks());
  lc.configure();
  lc.activate();
  rig.calls.clear();
  lc.shutdown("SIGTERM");
  EXPECT_EQ(lc.state(), LifecycleState::Finalized);
  EXPECT_EQ(rig.calls, (std::vector<std::string>{"quick_stop", "deactivate", "cleanup", "shutdown:SIGTERM"}));
  EXPECT_EQ(lc.quick_stops(), 1u);
  EXPECT_FALSE(rig.drives_enabled);
  lc.shutdown("again");  // idempotent
  EXPECT_EQ(rig.calls.size(), 4u);
  EXPECT_FALSE(lc.configure());  // finalized is final
}

TEST(Lifecycle, ShutdownFromInactiveDoesNotQuickStop) {
  Rig rig;
  Lifecycle lc(rig.hooks());
  lc.configure();
  rig.calls.clear();
  lc.shutdown("SIGINT");
  EXPECT_EQ(rig.calls, (std::vector<std::string>{"cleanup", "shutdown:SIGINT"}));
  EXPECT_EQ(lc.quick_stops(), 0u);
}

TEST(Lifecycle, ErrorWhileActiveQuickStopsAndUnconfigures) {
  Rig rig;
  Lifecycle lc(rig.hooks());
  lc.configure();
  lc.activate();
  rig.calls.clear();
  lc.error("CAN receive path silent for 0.5 s");
  EXPECT_EQ(lc.state(), LifecycleState::Unconfigured);
  EXPECT_EQ(rig.calls, (std::vector<std::string>{"quick_stop", "cleanup"}));
  // Drives stay disabled until the daemon is active again.
  EXPECT_FALSE(rig.drives_enabled);
  EXPECT_FALSE(lc.motion_allowed());
  EXPECT_TRUE(lc.configure());
  EXPECT_FALSE(rig.drives_enabled);
  EXPECT_TRUE(lc.activate());
  EXPECT_TRUE(rig.drives_enabled);
}

TEST(StateStore, RoundTripHistoryAndMap) {
  const auto dir = temp_dir("dvlc_state") / "drone0";
  {
    StateStore s(dir.string());
    ASSERT_TRUE(s.open()) << s.open().message;
    EXPECT_FALSE(s.load_history().has_value());  // first start
    EXPECT_FALSE(s.load_map().has_value());
    const nlohmann::json h = nlohmann::json::array(
        {{{"action_robot_id", 0}, {"statement", "explored the hall"}}, {{"action_robot_id", 2}, {"statement", "opened garage_door"}}});
    ASSERT_TRUE(s.save_history(h));
    std::vector<uint8_t> map(100000);
    for (size_t i = 0; i < map.size(); ++i) map[i] = static_cast<uint8_t>(i * 7);
    ASSERT_TRUE(s.save_map(map));
    EXPECT_EQ(s.stats().writes, 2u);
  }
  // "After a restart": a new store on the same folder.
  StateStore s(dir.string());
  ASSERT_TRUE(s.open());
  std::string err;
  auto h = s.load_history(&err);
  ASSERT_TRUE(h.has_value()) << err;
  ASSERT_EQ(h->size(), 2u);
  EXPECT_EQ((*h)[1]["statement"], "opened garage_door");
  auto m = s.load_map(&err);
  ASSERT_TRUE(m.has_value()) << err;
  ASSERT_EQ(m->size(), 100000u);
  EXPECT_EQ((*m)[12345], static_cast<uint8_t>(12345 * 7));
  // Atomic: no temporary left behind; files are private.
  for (const auto& e : fs::directory_iterator(dir)) EXPECT_EQ(e.path().filename().string().rfind(".", 0), std::string::npos);
  struct stat st {};
  ASSERT_EQ(::stat((dir / "history.json").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 077, 0u);
  fs::remove_all(dir.parent_path());
}

TEST(StateStore, OverwriteAndCorruptFiles) {
  const auto dir = temp_dir("dvlc_state2");
  StateStore s(dir.string());
  ASSERT_TRUE(s.open());
  ASSERT_TRUE(s.save_history({{"n", 1}}));
  ASSERT_TRUE(s.save_history({{"n", 2}}));
  EXPECT_EQ((*s.load_history())["n"], 2);
  std::ofstream(dir / "history.json") << "{not json";
  std::string err;
  EXPECT_FALSE(s.load_history(&err).has_value());
  EXPECT_NE(err.find("not a dvlc history file"), std::string::npos);
  std::ofstream(dir / "history.json") << R"({"format":"dvlc-history","version":99,"history":[]})";
  EXPECT_FALSE(s.load_history(&err).has_value());
  EXPECT_NE(err.find("version 99"), std::string::npos);
  EXPECT_FALSE(s.write_file("../escape", {}));
  fs::remove_all(dir);
}

TEST(StateStore, UnusableFolderIsReported) {
  const auto file = temp_dir("dvlc_state_file");
  std::ofstream(file) << "x";
  StateStore s(file.string());
  const auto st = s.open();
  EXPECT_FALSE(st);
  EXPECT_NE(st.message.find("not a folder"), std::string::npos);
  fs::remove(file);
  EXPECT_FALSE(StateStore("").open());
}

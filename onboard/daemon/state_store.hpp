#pragma once
// What must survive a restart, under the state directory (/var/lib/dvlc/<robot>
// with systemd's StateDirectory=): the robot's task history as JSON and its
// map as opaque bytes (the mapper's own serialization). Every file is written
// atomically: a temporary file in the same folder, fsync, rename over the
// old one, fsync of the folder — a crash or power cut leaves the old file or
// the new one, never a torn one.
//
//   <dir>/history.json  {"format": "dvlc-history", "version": 1, "history": ...}
//   <dir>/map.bin       the bytes given to save_map()
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "drivers/can/setup_status.hpp"

namespace dvlc::onboard {

struct StateStoreStats {
  uint64_t writes = 0;
  uint64_t bytes_written = 0;
  uint64_t write_errors = 0;
};

class StateStore {
 public:
  static constexpr const char* kHistoryFile = "history.json";
  static constexpr const char* kMapFile = "map.bin";
  static constexpr int kHistoryVersion = 1;

  explicit StateStore(std::string dir);

  // Creates the folder (mode 0700) when missing and checks it can be written.
  drivers::SetupStatus open();

  drivers::SetupStatus save_history(const nlohmann::json& history);
  // Nothing when there is no saved history (first start); `error` is set
  // when a file exists but cannot be read back.
  std::optional<nlohmann::json> load_history(std::string* error = nullptr) const;

  drivers::SetupStatus save_map(std::span<const uint8_t> bytes);
  std::optional<std::vector<uint8_t>> load_map(std::string* error = nullptr) const;

  // The atomic write under any name (a plain file name, no folders).
  drivers::SetupStatus write_file(const std::string& name, std::span<const uint8_t> bytes);
  std::optional<std::vector<uint8_t>> read_file(const std::string& name, std::string* error = nullptr) const;

  const std::string& dir() const { return dir_; }
  const StateStoreStats& stats() const { return stats_; }

 private:
  std::string dir_;
  StateStoreStats stats_;
};

}  // namespace dvlc::onboard

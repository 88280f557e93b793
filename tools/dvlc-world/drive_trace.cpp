#include "tools/dvlc-world/drive_trace.hpp"

#include <chrono>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "drivers/canopen/cia402.hpp"
#include "sim_hal/devices/sim_can_drives.hpp"
#include "sim_hal/kinematics/diff_drive_body.hpp"

namespace dvlc::tools {

DriveTrace::DriveTrace(const std::string& file) {
  if (file.empty()) return;
  out_ = std::make_unique<std::ofstream>(file, std::ios::trunc);
  if (!*out_) throw std::runtime_error("--drive-trace " + file + ": cannot be written");
}

void DriveTrace::record(uint64_t tick, double sim_s, int robot, bool live, const sim::DiffDriveBody* body,
                        sim::SimCanDrives& can) {
  if (!out_) return;
  nlohmann::json j{{"tick", tick}, {"sim_s", sim_s}, {"robot", robot}, {"live", live}};
  j["wall_ms"] = std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch())
                     .count();
  j["v"] = body ? body->speed() : 0.0;
  j["omega"] = body ? body->yaw_rate() : 0.0;
  nlohmann::json wheels = nlohmann::json::array();
  for (int i = 0; i < 2; ++i) {
    const auto* d = can.wheel(i);
    if (!d) continue;
    wheels.push_back({{"state", drivers::cia402::to_string(d->state())},
                      {"vel", d->output_velocity()},
                      {"quick_stops", d->stats().quick_stops},
                      {"hb_timeouts", d->stats().heartbeat_timeouts},
                      {"cmd_timeouts", d->stats().command_timeouts},
                      {"stop_reason", d->last_stop_reason()}});
  }
  j["wheels"] = wheels;
  *out_ << j.dump() << "\n";
  out_->flush();
}

}  // namespace dvlc::tools

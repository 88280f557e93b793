#pragma once
// dvlc-world --drive-trace FILE: one JSON line per tick for each robot whose
// base runs on simulated CiA 402 drives — what the world itself sees of the
// wheels, independent of the daemon's log (the SIGTERM test reads it):
//   {"tick": 812, "sim_s": 81.2, "wall_ms": 1765..., "robot": 2, "live": true,
//    "v": 0.31, "omega": 0.0,
//    "wheels": [{"state": "operation-enabled", "vel": 3.1, "quick_stops": 0,
//                "hb_timeouts": 0, "cmd_timeouts": 0, "stop_reason": ""}, ...]}
// v and omega are the body's (m/s, rad/s); vel the wheel output (rad/s).
#include <cstdint>
#include <fstream>
#include <memory>
#include <string>

namespace dvlc::sim {
class SimCanDrives;
class DiffDriveBody;
}  // namespace dvlc::sim

namespace dvlc::tools {

class DriveTrace {
 public:
  // "" = off; throws std::runtime_error when the file cannot be written.
  explicit DriveTrace(const std::string& file);
  bool enabled() const { return out_ != nullptr; }
  void record(uint64_t tick, double sim_s, int robot, bool live, const sim::DiffDriveBody* body, sim::SimCanDrives& can);

 private:
  std::unique_ptr<std::ofstream> out_;
};

}  // namespace dvlc::tools

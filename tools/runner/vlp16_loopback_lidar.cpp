#include "tools/runner/vlp16_loopback_lidar.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim_hal/sim_robot.hpp"

namespace dvlc::tools {

namespace {
constexpr int kFiringsPerPacket = 2 * drivers::vlp16::kBlocks;  // two firing sequences per block
constexpr auto kWaitSlice = std::chrono::milliseconds(20);
}  // namespace

int Vlp16LoopbackLidar::firings_per_turn(double rate_hz) {
  // A whole number of packets per turn: every turn starts a packet at
  // azimuth 0, and no packet carries firings of two turns.
  const double firings = 1.0 / (std::max(0.1, rate_hz) * kVlp16FiringCycleS);
  const long packets = std::max(1L, std::lround(firings / kFiringsPerPacket));
  return static_cast<int>(packets) * kFiringsPerPacket;
}

std::unique_ptr<Vlp16LoopbackLidar> Vlp16LoopbackLidar::open(hal::Lidar& sim, const hal::Clock& clock,
                                                             const Vlp16LoopbackConfig& cfg, std::string* error) {
  drivers::Vlp16LidarConfig dc;
  dc.bind_address = "127.0.0.1";
  dc.port = 0;
  dc.min_range = cfg.min_range;
  dc.max_range = cfg.max_range;
  dc.mount_height = sim.mount_height();
  drivers::SetupStatus st;
  auto driver = drivers::Vlp16Lidar::open(dc, clock, st);
  if (!driver) {
    if (error) *error = "--lidar vlp16: " + st.message;
    return nullptr;
  }
  drivers::Vlp16EncoderConfig enc;
  enc.columns = firings_per_turn(cfg.sweep_rate_hz);
  enc.scan_period_s = 1.0 / std::max(0.1, cfg.sweep_rate_hz);
  auto sender = drivers::Vlp16PacketSender::open("127.0.0.1", driver->port(), enc, st);
  if (!sender) {
    if (error) *error = "--lidar vlp16: " + st.message;
    return nullptr;
  }
  return std::unique_ptr<Vlp16LoopbackLidar>(
      new Vlp16LoopbackLidar(sim, cfg, enc, std::move(driver), std::move(sender)));
}

Vlp16LoopbackLidar::Vlp16LoopbackLidar(hal::Lidar& sim, const Vlp16LoopbackConfig& cfg,
                                       drivers::Vlp16EncoderConfig enc, std::unique_ptr<drivers::Vlp16Lidar> driver,
                                       std::unique_ptr<drivers::Vlp16PacketSender> sender)
    : sim_(sim), cfg_(cfg), encoder_(enc), driver_(std::move(driver)), sender_(std::move(sender)) {}

void Vlp16LoopbackLidar::drain() {
  if (auto s = driver_->poll()) ready_ = std::move(s);
}

std::optional<hal::LidarScan> Vlp16LoopbackLidar::poll() {
  auto sweep = sim_.poll();
  if (sweep) {
    ++stats_.sweeps_in;
    stats_.points_in += sweep->points.size();
    encoder_.encode(*sweep, packets_);
    const uint64_t before = driver_->stats().datagrams;
    uint64_t sent = 0;
    const size_t chunk = static_cast<size_t>(std::max(1, cfg_.chunk_packets));
    for (size_t i = 0; i < packets_.size(); ++i) {
      if (sender_->send_packet(packets_[i]) == hal::IoResult::Ok) ++sent;
      else ++stats_.send_errors;
      if ((i + 1) % chunk == 0) drain();
    }
    stats_.packets_sent += sent;
    // Every packet sent must arrive before the sweep is ended (loopback
    // delivers at once, but a loaded machine may delay the softirq).
    drain();
    auto waited = std::chrono::milliseconds(0);
    while (driver_->stats().datagrams - before < sent && waited < cfg_.max_wait) {
      driver_->wait_readable(kWaitSlice);
      waited += kWaitSlice;
      drain();
    }
    if (driver_->stats().datagrams - before < packets_.size()) ++stats_.sweeps_incomplete;
    driver_->end_sweep();
    drain();
  } else {
    drain();  // stray datagrams (none expected between sweeps)
  }
  stats_.packets_received = driver_->stats().datagrams;
  if (!ready_) return std::nullopt;
  std::optional<hal::LidarScan> out;
  out.swap(ready_);
  ++stats_.sweeps_out;
  stats_.points_out += out->points.size();
  return out;
}

nlohmann::json Vlp16LoopbackLidar::report() const {
  const auto& a = driver_->assembler_stats();
  const auto& d = driver_->stats();
  const auto& e = encoder_.stats();
  return {{"port", driver_->port()},
          {"firings_per_turn", Vlp16LoopbackLidar::firings_per_turn(cfg_.sweep_rate_hz)},
          {"packets_per_sweep", encoder_.packets_per_scan()},
          {"sweeps_in", stats_.sweeps_in},
          {"points_in", stats_.points_in},
          {"points_encoded", e.points},
          {"points_merged", e.points_merged},
          {"packets_sent", stats_.packets_sent},
          {"send_errors", stats_.send_errors},
          {"packets_received", d.datagrams},
          {"wrong_size", d.wrong_size},
          {"bad_packets", a.bad_packets},
          {"sweeps_assembled", a.scans},
          {"sweeps_out", stats_.sweeps_out},
          {"points_out", stats_.points_out},
          {"out_of_range", a.out_of_range},
          {"sweeps_incomplete", stats_.sweeps_incomplete}};
}

std::unique_ptr<Vlp16LoopbackLidar> route_lidar_through_vlp16(sim::SimRobot& robot, const hal::Clock& clock) {
  const auto& rc = robot.config();
  Vlp16LoopbackConfig cfg;
  cfg.sweep_rate_hz = rc.lidar_rate_hz;
  // The driver's range filter lets every simulated return through (range
  // noise may carry one a little past the simulator's limits).
  cfg.min_range = std::max(0.0, rc.lidar.min_range - 0.05);
  cfg.max_range = std::min(100.0, rc.lidar.max_range + 1.0);  // the VLP-16 reaches 100 m
  std::string err;
  auto lidar = Vlp16LoopbackLidar::open(robot.lidar(), clock, cfg, &err);
  if (!lidar) throw std::runtime_error("robot " + std::to_string(rc.id) + ": " + err);
  robot.hal().lidar = lidar.get();
  return lidar;
}

}  // namespace dvlc::tools

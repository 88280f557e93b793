#include "drivers/lidar/vlp16_scan_assembler.hpp"

namespace dvlc::drivers {

bool Vlp16ScanAssembler::add_packet(std::span<const uint8_t> bytes, hal::Time received) {
  vlp16::Packet p;
  const auto r = vlp16::decode_packet(bytes, p);
  if (r != vlp16::DecodeResult::Ok) {
    ++stats_.packets;
    ++stats_.bad_packets;
    stats_.last_error = r;
    return false;
  }
  return add_packet(p, received);
}

bool Vlp16ScanAssembler::add_packet(const vlp16::Packet& packet, hal::Time received) {
  ++stats_.packets;
  bool completed = false;
  vlp16::Point pt;
  for (int b = 0; b < vlp16::kBlocks; ++b) {
    for (int seq = 0; seq < 2; ++seq) {
      const int az = vlp16::firing_azimuth(packet, b, seq);
      if (prev_az_ >= 0) {
        const int delta = (az - prev_az_ + 36000) % 36000;
        if (delta < 18000) {  // forward
          if (prev_az_ + delta >= 36000 && current_started_) {
            complete();
            completed = true;
          }
          prev_az_ = az;
        }
      } else {
        prev_az_ = az;
      }
      if (!current_started_) {
        current_.stamp = received;
        current_started_ = true;
      }
      for (int l = 0; l < vlp16::kLasers; ++l)
        if (vlp16::to_point(packet, b, seq * vlp16::kLasers + l, pt)) add_point(pt);
    }
  }
  return completed;
}

void Vlp16ScanAssembler::add_point(const vlp16::Point& p) {
  if (p.distance < cfg_.min_range || p.distance > cfg_.max_range) {
    ++stats_.out_of_range;
    return;
  }
  current_.points.push_back({p.x, p.y, p.z});
  current_.ring.push_back(p.ring);
}

void Vlp16ScanAssembler::complete() {
  if (done_) ++stats_.scans_overwritten;
  ++stats_.scans;
  stats_.points += current_.points.size();
  done_ = std::move(current_);
  current_ = hal::LidarScan{};
  current_.points.reserve(done_->points.size());
  current_.ring.reserve(done_->ring.size());
  current_started_ = false;
}

bool Vlp16ScanAssembler::flush() {
  if (!current_started_) return false;
  complete();
  return true;
}

std::optional<hal::LidarScan> Vlp16ScanAssembler::take() {
  std::optional<hal::LidarScan> out;
  out.swap(done_);
  return out;
}

}  // namespace dvlc::drivers

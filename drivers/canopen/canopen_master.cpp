#include "drivers/canopen/canopen_master.hpp"

#include <cstdio>

namespace dvlc::drivers::canopen {

CanopenMaster::CanopenMaster(hal::CanBus& bus, const hal::Clock& clock, const MasterConfig& cfg)
    : bus_(bus), clock_(clock), cfg_(cfg), sdo_(bus, cfg.sdo_timeout, cfg.send_deadline) {}

Cia402Drive& CanopenMaster::add_drive(const DriveConfig& cfg) {
  drives_.push_back(std::make_unique<Cia402Drive>(cfg, cfg_.node_id, bus_, sdo_, cfg_.send_deadline));
  return *drives_.back();
}

Cia402Drive* CanopenMaster::drive(uint8_t node) {
  for (auto& d : drives_)
    if (d->config().node == node) return d.get();
  return nullptr;
}

const NodeInfo* CanopenMaster::node(uint8_t id) const {
  auto it = nodes_.find(id);
  return it == nodes_.end() ? nullptr : &it->second;
}

void CanopenMaster::send_nmt(NmtCommand cmd, uint8_t node) {
  if (bus_.send(encode_nmt(cmd, node), cfg_.send_deadline) != hal::IoResult::Ok) ++stats_.send_failures;
}

void CanopenMaster::dispatch(const hal::CanFrame& f, hal::Time now) {
  if (f.extended || f.error) {
    ++stats_.unhandled;
    return;
  }
  if (sdo_.handle(f, now)) return;
  const uint32_t fn = f.id & 0x780;
  const uint8_t node = static_cast<uint8_t>(f.id & 0x7F);
  if (fn == kHeartbeatBase) {
    if (auto hb = decode_heartbeat(f)) {
      auto& n = nodes_[hb->node];
      n.state = hb->state;
      n.last_heartbeat = now;
      n.lost = false;
      if (auto* d = drive(hb->node)) d->handle_heartbeat(hb->state, now);
    }
    return;
  }
  if (fn == kEmcyBase && node != 0) {
    if (auto e = decode_emcy(f)) {
      ++stats_.emcy;
      if (auto* d = drive(e->node)) d->handle_emcy(*e, now);
    }
    return;
  }
  if (fn == kTpdoBase[0] && node != 0) {
    if (auto* d = drive(node)) {
      d->handle_tpdo(f, now);
      return;
    }
  }
  ++stats_.unhandled;
}

void CanopenMaster::poll(hal::Time now) {
  ++stats_.polls;
  hal::CanFrame f;
  for (int i = 0; i < kMaxFramesPerPoll && bus_.receive(f, hal::Duration::zero()) == hal::IoResult::Ok; ++i) {
    ++stats_.frames_in;
    dispatch(f, now);
  }
  if (!last_heartbeat_ || now - *last_heartbeat_ >= cfg_.heartbeat_period) {
    if (bus_.send(encode_heartbeat(cfg_.node_id, NmtState::Operational), cfg_.send_deadline) == hal::IoResult::Ok) {
      ++stats_.heartbeats_sent;
      last_heartbeat_ = now;
    } else {
      ++stats_.send_failures;
    }
  }
  if (cfg_.sync_period > hal::Duration::zero() && (!last_sync_ || now - *last_sync_ >= cfg_.sync_period)) {
    if (bus_.send(encode_sync(), cfg_.send_deadline) == hal::IoResult::Ok) ++stats_.syncs_sent;
    last_sync_ = now;
  }
  sdo_.poll(now);
  for (auto& [id, n] : nodes_) {
    if (!n.lost && now - n.last_heartbeat > cfg_.node_heartbeat_timeout) {
      n.lost = true;
      ++stats_.nodes_lost;
      if (auto* d = drive(id)) d->node_lost(now);
    }
  }
  for (auto& d : drives_) d->poll(now);
}

std::string CanopenMaster::status() const {
  char buf[256];
  std::snprintf(buf, sizeof buf,
                "canopen master node %u: polls=%llu in=%llu heartbeats=%llu emcy=%llu unhandled=%llu lost=%llu "
                "sdo(req=%llu ok=%llu abort=%llu timeout=%llu)",
                cfg_.node_id, static_cast<unsigned long long>(stats_.polls),
                static_cast<unsigned long long>(stats_.frames_in),
                static_cast<unsigned long long>(stats_.heartbeats_sent), static_cast<unsigned long long>(stats_.emcy),
                static_cast<unsigned long long>(stats_.unhandled), static_cast<unsigned long long>(stats_.nodes_lost),
                static_cast<unsigned long long>(sdo_.stats().requests),
                static_cast<unsigned long long>(sdo_.stats().completed),
                static_cast<unsigned long long>(sdo_.stats().aborted),
                static_cast<unsigned long long>(sdo_.stats().timeouts));
  std::string s = buf;
  s += "\n  bus: " + bus_.status();
  for (const auto& d : drives_) s += "\n  " + d->status();
  return s;
}

}  // namespace dvlc::drivers::canopen

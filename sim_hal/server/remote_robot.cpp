#include "sim_hal/server/remote_robot.hpp"

namespace dvlc::sim {

std::unique_ptr<RemoteRobot> RemoteRobot::open(const RemoteRobotConfig& cfg, std::string* error) {
  std::unique_ptr<RemoteRobot> r(new RemoteRobot());
  r->cfg_ = cfg;
  r->link_ = SimLink::open_robot(cfg.link, cfg.id, error);
  if (!r->link_) return nullptr;
  r->lidar_ = std::make_unique<RemoteLidar>(cfg.lidar_max_range, cfg.lidar_mount_height);
  for (const auto& c : cfg.cameras) r->cameras_.push_back(std::make_unique<RemoteCamera>(c));
  hal::RobotHal& h = r->hal_;
  h.clock = &r->clock_;
  h.pose = &r->pose_;
  h.lidar = r->lidar_.get();
  for (auto& c : r->cameras_) h.cameras.push_back(c.get());
  h.body_radius = cfg.body_radius;
  if (cfg.body == RemoteBody::Drone) {
    r->flight_ = std::make_unique<RemoteFlight>(cfg.max_speed, cfg.max_accel);
    h.flight = r->flight_.get();
  } else if (cfg.with_actuators) {
    r->base_ = std::make_unique<RemoteBase>(cfg.max_speed, cfg.max_yaw_rate);
    r->arm_ = std::make_unique<RemoteArm>(cfg.arm_model);
    h.base = r->base_.get();
    h.arm = r->arm_.get();
    h.arm_model = cfg.arm_model;
  }
  return r;
}

void RemoteRobot::hello(const std::string& json) { link_->send(SimKind::Hello, clock_.now(), ++sent_, encode_text(json)); }

void RemoteRobot::handle(const SimMessage& m) {
  switch (m.kind) {
    case SimKind::Body:
      if (auto b = decode_body(m.payload)) {
        ++stats_.bodies;
        pose_.feed(m.time, b->pose);
        if (flight_) flight_->feed(*b);
        if (base_) base_->feed(*b);
        if (arm_ && b->has_arm) arm_->feed(*b, false);
      } else {
        ++stats_.decode_errors;
      }
      break;
    case SimKind::Lidar:
      if (auto f = decode_lidar(m.payload)) {
        ++stats_.sweeps;
        lidar_->feed(std::move(*f));
      } else {
        ++stats_.decode_errors;
      }
      break;
    case SimKind::Camera:
      if (auto f = decode_camera(m.payload); f && f->index >= 0) {
        ++stats_.frames;
        const size_t i = static_cast<size_t>(f->index);
        if (i < cameras_.size()) cameras_[i]->feed(std::move(*f));
      } else {
        ++stats_.decode_errors;
      }
      break;
    case SimKind::End:
      ended_ = true;
      end_reason_ = decode_text(m.payload);
      break;
    default: break;
  }
}

bool RemoteRobot::next_tick(hal::Duration timeout) {
  if (tick_open_) return true;
  auto pull = [&] {
    for (auto& m : link_->take()) queue_.push_back(std::move(m));
  };
  pull();
  bool waited = false;
  for (;;) {
    while (!queue_.empty()) {
      SimMessage m = std::move(queue_.front());
      queue_.pop_front();
      if (m.kind == SimKind::Tick) {
        tick_ = m.seq;
        clock_.set(m.time);
        tick_open_ = true;
        ++stats_.ticks;
        return true;
      }
      handle(m);
    }
    if (waited || timeout <= hal::Duration::zero()) return false;
    waited = true;
    if (link_->wait(timeout)) pull();
  }
}

void RemoteRobot::finish_tick() {
  if (!tick_open_) return;
  const hal::Time t = clock_.now();
  if (flight_)
    if (auto c = flight_->take()) {
      link_->send(SimKind::Flight, t, ++sent_, encode(*c));
      ++stats_.commands;
    }
  if (base_)
    if (auto c = base_->take()) {
      link_->send(SimKind::Base, t, ++sent_, encode(*c));
      ++stats_.commands;
    }
  if (arm_)
    if (auto c = arm_->take()) {
      link_->send(SimKind::Arm, t, ++sent_, encode(*c));
      ++stats_.commands;
    }
  link_->send(SimKind::Ack, t, tick_, {});
  tick_open_ = false;
}

void RemoteRobot::send_event(const std::string& json) { link_->send(SimKind::Event, clock_.now(), ++sent_, encode_text(json)); }
void RemoteRobot::send_status(const std::string& json) { link_->send(SimKind::Status, clock_.now(), ++sent_, encode_text(json)); }
void RemoteRobot::send_bye(const std::string& reason) { link_->send(SimKind::Bye, clock_.now(), ++sent_, encode_text(reason)); }

}  // namespace dvlc::sim

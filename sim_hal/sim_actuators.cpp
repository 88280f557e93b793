#include <cmath>

#include "sim_hal/sim_arm.hpp"
#include "sim_hal/sim_base.hpp"
#include "sim_hal/sim_camera.hpp"
#include "sim_hal/sim_flight.hpp"
#include "sim_hal/sim_lidar.hpp"

namespace dvlc::sim {

namespace {
hal::Duration period_of(double hz) { return hal::from_seconds(hz > 0 ? 1.0 / hz : 0.0); }
// The first sample time at or after `now` on the grid of `period`.
bool due(hal::Time now, hal::Time& next, hal::Duration period, bool& started) {
  if (started && now < next) return false;
  started = true;
  if (period.count() <= 0) {
    next = now;
    return true;
  }
  next += period * ((now - next) / period + 1);
  if (next <= now) next = now + period;
  return true;
}
}  // namespace

SimLidar::SimLidar(const World& world, const Body& body, LidarParams params, uint64_t seed, double rate_hz)
    : world_(world), body_(body), lidar_(world, params, seed), period_(period_of(rate_hz)) {}

std::optional<hal::LidarScan> SimLidar::poll() {
  if (!due(world_.now(), next_, period_, started_)) return std::nullopt;
  return lidar_.scan(body_.pose(), world_.now());
}

void SimLidar::prepare(int chunk) {
  if (started_ && world_.now() < next_) return;  // as due(), without taking the sample
  lidar_.prepare(body_.pose(), chunk);
}

void SimLidar::prefinish() {
  if (started_ && world_.now() < next_) return;
  lidar_.prefinish(body_.pose(), world_.now());
}

SimCamera::SimCamera(const World& world, const Body& body, hal::CameraInfo info, double rate_hz)
    : world_(world), body_(body), info_(std::move(info)), camera_(world), period_(period_of(rate_hz)) {}

void SimCamera::refresh() {
  bool started = have_;
  if (!due(world_.now(), next_, period_, started)) return;
  camera_.render(body_.pose(), info_, image_, &ids_, world_.now());
  have_ = true;
}

std::optional<hal::Image> SimCamera::latest() {
  refresh();
  return image_;
}

const InstanceImage& SimCamera::latest_instances() {
  refresh();
  return ids_;
}

hal::ActuatorState SimFlight::state() const {
  const Vec2 v = body_.velocity();
  return std::hypot(v.x, v.y) > 1e-3 ? hal::ActuatorState::Moving : hal::ActuatorState::Ready;
}

hal::ActuatorState SimBase::state() const {
  return std::abs(body_.speed()) > 1e-3 || std::abs(body_.yaw_rate()) > 1e-3 ? hal::ActuatorState::Moving
                                                                            : hal::ActuatorState::Ready;
}

}  // namespace dvlc::sim

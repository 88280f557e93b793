#pragma once
// Everything a robot's agent may touch of its body. Pointers that a body does
// not have are null (a drone has no Base and no Arm; a manipulator no Flight).
#include <vector>

#include "hal/actuators.hpp"
#include "hal/arm_model.hpp"
#include "hal/clock.hpp"
#include "hal/sensors.hpp"

namespace dvlc::hal {

struct RobotHal {
  const Clock* clock = nullptr;
  PoseSource* pose = nullptr;
  Lidar* lidar = nullptr;
  std::vector<Camera*> cameras;  // front, left, back, right
  Base* base = nullptr;
  Flight* flight = nullptr;
  Arm* arm = nullptr;
  ArmModel arm_model;  // meaningful when arm != nullptr
  double body_radius = 0.3;
};

}  // namespace dvlc::hal

#pragma once
// A small room rendered by the simulated camera, for the vision tests.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <map>
#include <memory>
#include <string>

#include "sim_hal/sensors/camera_sim.hpp"
#include "sim_hal/world/scenario_loader.hpp"
#include "sim_hal/world/world.hpp"

namespace dvlc::test {

// A 6 x 6 m room holding `objects` (YAML lines of the objects list).
inline std::string room_yaml(const std::string& objects, const std::string& success = "objects: []") {
  return fmt::format(R"(name: room
size: [6.0, 6.0]
walls:
  - [[0,0],[6,0],[6,6],[0,6],[0,0]]
rooms:
  - {{name: room, type: Office, polygon: [[0,0],[6,0],[6,6],[0,6]]}}
objects:
{}
robots:
  - {{id: 0, start: [0.6, 0.6, 0.0]}}
mission:
  instruction: "Look around."
  success:
    {}
  budget_s: 60
)",
                     objects, success);
}

struct Scene {
  std::unique_ptr<sim::World> world;
  std::unique_ptr<sim::CameraSim> camera;
  hal::Image image;
  sim::InstanceImage ids;

  explicit Scene(const std::string& objects) {
    auto r = sim::load_scenario_text(room_yaml(objects));
    EXPECT_TRUE(r.ok()) << r.error_text();
    world = std::make_unique<sim::World>(r.scenario);
    camera = std::make_unique<sim::CameraSim>(*world);
  }
  // Renders the front camera of a body at (x, y, z) looking along yaw.
  const hal::Image& look(double x, double y, double z, double yaw) {
    hal::CameraInfo info;  // 320 x 240, 90 degrees
    camera->render({x, y, z, yaw}, info, image, &ids);
    return image;
  }
  // The name of the object most of a box's pixels belong to ("" none).
  std::string owner(int x0, int y0, int x1, int y1) const {
    std::map<uint16_t, int> n;
    for (int v = y0; v < y1; ++v)
      for (int u = x0; u < x1; ++u) ++n[ids.at(u, v)];
    uint16_t best = 0;
    int most = 0;
    for (auto [id, c] : n)
      if (id >= sim::kObjectIdBase && c > most) most = c, best = id;
    return best ? world->scenario().objects[best - sim::kObjectIdBase].name : "";
  }
};

}  // namespace dvlc::test

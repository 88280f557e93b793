#pragma once
// Sample requests of every prompt type (with synthetic images the built-in
// reasoner can read) for the backend tests, unit and integration.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include "hal/object_vocabulary.hpp"
#include "onboard/mapping/minimap_legend.hpp"
#include "onboard/reasoning/contracts.hpp"

namespace dvlc::onboard::backend_test {

inline hal::Image blank(int w, int h, hal::Rgb c = {128, 128, 128}) {
  hal::Image img;
  img.width = w;
  img.height = h;
  img.rgb.resize(static_cast<size_t>(w) * h * 3);
  for (size_t i = 0; i < img.rgb.size(); i += 3) {
    img.rgb[i] = c.r;
    img.rgb[i + 1] = c.g;
    img.rgb[i + 2] = c.b;
  }
  return img;
}

inline void fill(hal::Image& img, int u0, int v0, int u1, int v1, hal::Rgb c) {
  for (int v = std::max(0, v0); v < std::min(img.height, v1); ++v)
    for (int u = std::max(0, u0); u < std::min(img.width, u1); ++u) {
      uint8_t* p = img.at(u, v);
      p[0] = c.r;
      p[1] = c.g;
      p[2] = c.b;
    }
}

inline std::vector<RobotDescription> team() {
  return {{0, "drone", "quadcopter with cameras and a lidar", {"search", "fly"}},
          {1, "drone", "quadcopter with cameras and a lidar", {"search", "fly"}},
          {2, "mobile_manipulator", "wheeled base with an arm", {"search", "navigate", "open_door", "pick_up", "place"}}};
}

inline hal::Image clock_photo() {
  hal::Image img = blank(640, 480);
  fill(img, 300, 200, 340, 250, hal::find_object_class("clock")->colour);
  return img;
}

inline hal::Image minimap() {
  namespace mm = minimap;
  hal::Image img = blank(mm::kWidth, mm::kHeight, mm::kUnknown);
  fill(img, 60, 60, 420, 360, mm::kExplored);
  fill(img, 95, 98, 106, 103, mm::kSelf);  // a small cross
  fill(img, 98, 95, 103, 106, mm::kSelf);
  fill(img, 193, 93, 208, 108, mm::candidate_colour(3));
  fill(img, 293, 293, 308, 308, mm::candidate_colour(4));
  return img;
}

const std::vector<HistoryEntry> kHistory = {{0, "found the clock in the hall"}};
const std::string kTask = "Find the clock and check the garage.";

// One request per prompt template (eleven: follower review twice).
inline std::vector<ReasonerRequest> sample_requests(int robot = 1) {
  std::vector<ReasonerRequest> out;
  RoomClassificationRequest rc;
  rc.areas = {{"1", 6, 4, {"bed,1,1", "wardrobe,2,2"}}, {"2", 12, 2, {}}};
  out.push_back(make_request(robot, rc));
  PlaceSelectionRequest ps{kTask, {{0, "a kitchen with a sink"}}, {{5, "clock"}}};
  out.push_back(make_request(robot, ps));
  AllocationRequest al{robot, kTask, team(), {}};
  out.push_back(make_leader_request(al));
  al.task_assign_chat = {"find the clock, search the garage, open the garage door"};
  out.push_back(make_follower_request(al, false));
  out.push_back(make_follower_request(al, true));
  ExplorationRequest ex;
  ex.candidate_ids = {3, 4};
  ex.teammate_ids = {4};
  ex.overall_task = kTask;
  ex.minimap = minimap();
  out.push_back(make_request(robot, ex));
  GroundingRequest gr{{"clock"}, 1, clock_photo()};
  out.push_back(make_request(robot, gr));
  VerificationRequest vr{robot, kTask, {}, {blank(640, 480), clock_photo()}};
  out.push_back(make_request(robot, vr));
  BlockedDoorRequest bd{robot, team(), 2, blank(640, 480)};
  out.push_back(make_request(robot, bd));
  TaskSummaryRequest ts{robot, kTask, kHistory, {clock_photo()}};
  out.push_back(make_request(robot, ts));
  TerminationRequest tr{robot, kTask, kHistory, "a hallway with a clock"};
  out.push_back(make_request(robot, tr));
  return out;
}

// A fresh empty folder under the build's temp dir.
inline std::filesystem::path temp_dir(const std::string& name) {
  auto p = std::filesystem::temp_directory_path() / ("dvlc_backends_" + name + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

}  // namespace dvlc::onboard::backend_test

// dvlc-world render --scenario NAME|FILE --out DIR: the ground truth from
// above (DIR/topdown.png) and each robot's four camera images at its start
// (DIR/robot<id>_<front|left|back|right>.png).
#include <fmt/format.h>

#include <cstdio>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "onboard/reasoning/image_codec.hpp"
#include "sim_hal/sensors/camera_sim.hpp"
#include "sim_hal/sensors/topdown_renderer.hpp"
#include "sim_hal/sim_robot.hpp"
#include "sim_hal/world/scenario_loader.hpp"
#include "sim_hal/world/world.hpp"
#include "tools/dvlc-world/commands.hpp"

namespace dvlc::tools {

namespace {
struct RenderArgs {
  std::string scenario;
  std::string out;
  std::string team;
  std::vector<double> view;  // x, y, yaw[, height]: extra views from a free pose
  int width = 320, height = 240;
};

int run_render(const RenderArgs& a) {
  const auto path = sim::resolve_scenario(a.scenario);
  if (!path) {
    std::fprintf(stderr, "render: no scenario named or at '%s' (looked in $DVLC_SCENARIOS and config/scenarios)\n",
                 a.scenario.c_str());
    return 2;
  }
  const auto loaded = sim::load_scenario_file(*path);
  if (!loaded.ok()) {
    std::fputs(loaded.error_text().c_str(), stderr);
    return 1;
  }
  std::error_code ec;
  std::filesystem::create_directories(a.out, ec);
  if (ec) {
    std::fprintf(stderr, "render: cannot create %s: %s\n", a.out.c_str(), ec.message().c_str());
    return 2;
  }
  const std::string team_path = a.team.empty() ? sim::default_team_file() : a.team;
  const auto team = sim::load_team_body_types(team_path);
  sim::World world(loaded.scenario);
  int written = 0;
  auto save = [&](const std::string& name, const hal::Image& img) {
    const std::string file = (std::filesystem::path(a.out) / name).string();
    if (!onboard::write_png(file, img)) {
      std::fprintf(stderr, "render: cannot write %s\n", file.c_str());
      return false;
    }
    ++written;
    return true;
  };
  if (!save("topdown.png", sim::TopdownRenderer(world).render())) return 2;
  sim::CameraSim cam(world);
  for (const auto& r : world.scenario().robots) {
    const auto it = team.find(r.id);
    const sim::BodyType type = it != team.end() ? it->second : sim::default_body_type(r.id);
    const sim::SimRobotConfig cfg = sim::SimRobotConfig::for_type(r.id, type);
    const hal::Pose body{r.x, r.y, cfg.body_height(), r.yaw};
    for (const auto& info : sim::CameraSim::standard_rig(cfg.camera_mount_height, a.width, a.height)) {
      hal::Image img;
      cam.render(body, info, img, nullptr);
      if (!save(fmt::format("robot{}_{}.png", r.id, info.name), img)) return 2;
    }
    std::printf("%s", fmt::format("robot {} ({}) at ({:.2f}, {:.2f}, yaw {:.2f})\n", r.id, sim::to_string(type), r.x,
                                  r.y, r.yaw)
                          .c_str());
  }
  if (a.view.size() >= 3) {
    const hal::Pose eye{a.view[0], a.view[1], a.view.size() >= 4 ? a.view[3] : 1.0, a.view[2]};
    for (const auto& info : sim::CameraSim::standard_rig(0.0, a.width, a.height)) {
      hal::Image img;
      cam.render(eye, info, img, nullptr);
      if (!save(fmt::format("view_{}.png", info.name), img)) return 2;
    }
  }
  std::printf("%s", fmt::format("wrote {} images of {} to {}\n", written, *path, a.out).c_str());
  return 0;
}
}  // namespace

void add_render_command(CLI::App& app, int& exit_code) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "top-down ground truth and every robot's four camera images at its start");
  cmd->add_option("--scenario", args->scenario, "scenario name (home) or file")->required();
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_option("--team", args->team, "team file for robot types (default: config/team.yaml)");
  cmd->add_option("--view", args->view, "also render the four cameras at X,Y,YAW[,HEIGHT] (view_<camera>.png)")
      ->delimiter(',')
      ->expected(3, 4);
  cmd->add_option("--width", args->width, "camera image width")->check(CLI::Range(16, 4096));
  cmd->add_option("--height", args->height, "camera image height")->check(CLI::Range(16, 4096));
  cmd->callback([args, &exit_code] { exit_code = run_render(*args); });
}

}  // namespace dvlc::tools

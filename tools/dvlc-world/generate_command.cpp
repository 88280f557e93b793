// dvlc-world generate --kind home|hospital|ruins --seed N --out FILE: writes a
// procedurally generated, validated scenario.
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>

#include "sim_hal/world/scenario_loader.hpp"
#include "sim_hal/world/scenario_writer.hpp"
#include "sim_hal/world/world_generator.hpp"
#include "tools/dvlc-world/commands.hpp"

namespace dvlc::tools {

namespace {
struct GenerateArgs {
  std::string kind = "home";
  uint64_t seed = 1;
  std::string out;
};
}  // namespace

void add_generate_command(CLI::App& app, int& exit_code) {
  auto a = std::make_shared<GenerateArgs>();
  CLI::App* cmd = app.add_subcommand("generate", "write a procedurally generated scenario");
  cmd->add_option("--kind", a->kind, "home, hospital or ruins")->check(CLI::IsMember({"home", "hospital", "ruins"}));
  cmd->add_option("--seed", a->seed, "layout seed; the same seed gives the same file");
  cmd->add_option("--out", a->out, "scenario file to write (- for standard output)")->required();
  cmd->callback([a, &exit_code] {
    const auto kind = sim::parse_world_kind(a->kind);
    sim::Scenario s;
    try {
      s = sim::generate_scenario(*kind, a->seed);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "generate: %s\n", e.what());
      exit_code = 1;
      return;
    }
    const std::string yaml = sim::write_scenario_yaml(s);
    // The file we write must load clean; say so loudly if it does not.
    const auto check = sim::load_scenario_text(yaml, a->out);
    if (!check.ok()) {
      std::fputs(check.error_text().c_str(), stderr);
      exit_code = 1;
      return;
    }
    if (a->out == "-") {
      std::fputs(yaml.c_str(), stdout);
    } else {
      std::string why;
      if (!sim::write_scenario_file(s, a->out, &why)) {
        std::fprintf(stderr, "generate: %s\n", why.c_str());
        exit_code = 1;
        return;
      }
      std::printf("%s", fmt::format("wrote {} ({} {} x {} m, {} rooms, {} doors, {} objects): {}\n", a->out, a->kind,
                                    s.size.x, s.size.y, s.rooms.size(), s.doors.size(), s.objects.size(),
                                    s.mission.instruction)
                            .c_str());
    }
    exit_code = 0;
  });
}

}  // namespace dvlc::tools

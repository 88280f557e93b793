// dvlc-world check FILE...: validates scenario files, printing a summary per
// good file and every problem of a bad one as file:line: field: message.
#include <fmt/format.h>

#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "sim_hal/world/scenario_loader.hpp"
#include "tools/dvlc-world/commands.hpp"

namespace dvlc::tools {

void add_check_command(CLI::App& app, int& exit_code) {
  auto files = std::make_shared<std::vector<std::string>>();
  CLI::App* cmd = app.add_subcommand("check", "validate scenario files (a path or a name such as home)");
  cmd->add_option("files", *files, "scenario files or names")->required();
  cmd->callback([files, &exit_code] {
    int bad = 0;
    for (const auto& f : *files) {
      const auto path = sim::resolve_scenario(f);
      const auto r = sim::load_scenario_file(path.value_or(f));
      if (r.ok()) {
        const auto& s = r.scenario;
        std::printf("%s", fmt::format("OK: {} ({} walls, {} doors, {} rooms, {} objects, {} robots)\n", path.value_or(f),
                                      s.walls.size(), s.doors.size(), s.rooms.size(), s.objects.size(), s.robots.size())
                              .c_str());
      } else {
        ++bad;
        std::fputs(r.error_text().c_str(), stderr);
        std::fprintf(stderr, "%s", fmt::format("FAILED: {} ({} errors)\n", path.value_or(f), r.errors.size()).c_str());
      }
    }
    exit_code = bad ? 1 : 0;
  });
}

}  // namespace dvlc::tools

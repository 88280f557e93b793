// dvlc status: a live table of the team from the team link's state topic
// (dvlc_state: mode, goal, steps), the goal topic and the link's presence
// (health): one row per robot. With a fleet key (--fleet-key, else the team
// file's fleet_key_file) only messages that pass the team's authentication
// count (tools/dvlc/fleet_operator_link.hpp); a line under the table says
// how many were accepted and rejected.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <map>
#include <thread>

#include "drivers/can/steady_clock.hpp"
#include "tools/dvlc/commands.hpp"
#include "tools/dvlc/fleet_operator_link.hpp"
#include "tools/dvlcd/operator_team_link.hpp"

namespace dvlc::tools {

namespace {

struct Row {
  std::string mode = "?";
  std::optional<hal::Vec2> target;
  int steps = 0;
  hal::Time heard{-1};
};

std::string table(const std::vector<int>& ids, const std::map<int, Row>& rows, const onboard::DdsTeamLink& link,
                  hal::Time now) {
  std::string s = fmt::format("{:<6} {:<8} {:<14} {:>6} {:>10}  {}\n", "robot", "mode", "target", "steps", "last msg", "link");
  for (int id : ids) {
    auto it = rows.find(id);
    const Row r = it == rows.end() ? Row{} : it->second;
    const std::string target = r.target ? fmt::format("({:.1f}, {:.1f})", r.target->x, r.target->y) : "-";
    const std::string age = r.heard.count() < 0 ? "never" : fmt::format("{:.1f} s", hal::to_seconds(now - r.heard));
    const auto lost = link.lost_teammates();
    const std::string health = link.is_alive(id) ? "alive"
                               : std::find(lost.begin(), lost.end(), id) != lost.end() ? "LOST"
                                                                                        : "unseen";
    s += fmt::format("{:<6} {:<8} {:<14} {:>6} {:>10}  {}\n", id, r.mode, target, r.steps, age, health);
  }
  return s;
}

}  // namespace

void add_status_command(CLI::App& app, int& exit_code) {
  auto* cmd = app.add_subcommand("status", "live table of a running team (mode, target, steps, last message, link)");
  auto o = std::make_shared<OperatorLinkOptions>();
  auto once = std::make_shared<double>(0.0);
  auto period = std::make_shared<double>(1.0);
  cmd->add_option("--team-domain", o->domain, "DDS domain of the team link");
  cmd->add_option("--cyclonedds", o->cyclonedds, "Cyclone DDS XML (default config/cyclonedds.xml)");
  cmd->add_option("--team", o->team_file, "team file (default config/team.yaml)");
  cmd->add_option("--once", *once, "listen this many seconds, print one table and exit (0 = live until Ctrl-C)");
  cmd->add_option("--period", *period, "seconds between tables (live)");
  cmd->add_option("--fleet-key", o->fleet_key,
                  "fleet key file (hex, mode 600) of an authenticated team (default: the team file's fleet_key_file)");
  cmd->callback([=, &exit_code] {
    try {
      drivers::SteadyClock clock;
      std::vector<int> ids;
      auto link = FleetOperatorLink::open(*o, kStatusOperatorId, &ids);
      std::map<int, Row> rows;
      const auto start = std::chrono::steady_clock::now();
      auto next = start;
      for (;;) {
        while (auto e = link->team().receive()) {
          if (std::holds_alternative<onboard::SealedMsg>(e->body)) continue;  // no key for it
          Row& r = rows[e->sender];
          r.heard = clock.now();
          if (const auto* st = std::get_if<onboard::RobotStateMsg>(&e->body)) {
            r.mode = st->mode;
            r.steps = st->steps;
            r.target = st->has_goal ? std::optional<hal::Vec2>(st->goal) : std::nullopt;
          } else if (const auto* g = std::get_if<onboard::GoalMsg>(&e->body)) {
            r.target = g->active ? std::optional<hal::Vec2>(g->goal) : std::nullopt;
          }
        }
        const auto now = std::chrono::steady_clock::now();
        if (*once > 0) {
          if (now - start >= std::chrono::duration<double>(*once)) {
            std::cout << table(ids, rows, link->dds(), clock.now()) << link->auth_summary() << "\n";
            exit_code = rows.empty() ? 1 : 0;
            return;
          }
        } else if (now >= next) {
          std::cout << "\033[2J\033[H" << table(ids, rows, link->dds(), clock.now()) << link->auth_summary() << "\n"
                    << std::flush;
          next = now + std::chrono::milliseconds(static_cast<int>(*period * 1000));
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
      }
    } catch (const std::exception& e) {
      std::cerr << "dvlc status: " << e.what() << "\n";
      exit_code = 2;
    }
  });
}

}  // namespace dvlc::tools

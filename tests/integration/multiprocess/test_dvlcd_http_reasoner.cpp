// dvlcd with the HTTP backend, as processes: dvlc-world and a manipulator's
// dvlcd whose robot YAML names a VLM server the test runs in-process (HTTP
// 500 on a fifth of the answers). The YAML's client settings reach the
// client that runs (image_format: jpeg: the server decodes JPEG photos;
// max_retries: 8: every 500 is retried, none given up on), and the world's
// report.json carries the robot's vlm_prompt_tokens, vlm_completion_tokens
// and vlm_retries as the daemon counted them. Domains 60, 61.
#include <gtest/gtest.h>

#include <regex>

#include "drivers/can/steady_clock.hpp"
#include "onboard/reasoning/vlm_server.hpp"
#include "tests/integration/multiprocess/daemon_team_fixture.hpp"
#include "tools/dvlc/operator_link.hpp"
#include "tools/dvlcd/operator_team_link.hpp"

namespace dvlc::test {
namespace {

using json = nlohmann::json;

TEST(DvlcdHttpReasoner, YamlClientSettingsAndVlmFiguresReachTheReport) {
  onboard::VlmServerConfig sc;
  sc.prompts_dir = DVLC_SOURCE_DIR "/prompts";
  sc.faults.http500 = 0.2;
  sc.faults.seed = 4;
  std::string err;
  auto server = onboard::VlmServer::start(sc, &err);
  ASSERT_TRUE(server) << err;

  SmallTeamOptions so;
  so.name = "http_reasoner";
  so.team_domain = 60;
  so.sim_domain = 61;
  so.speed = 0;  // as fast as the daemon goes
  so.budget_s = 300;
  so.drive_trace = false;
  SmallTeam t(so);
  for (const auto& r : t.plan.robots) {
    std::string y = slurp(r.config);
    const std::regex line(R"(\nreasoner: \{[^\n]*\}\n)");
    ASSERT_TRUE(std::regex_search(y, line)) << y;
    y = std::regex_replace(y, line,
                           "\nreasoner: {backend: http, base_url: '" + server->base_url() +
                               "', model: dvlc-builtin, max_retries: 8, image_format: jpeg, "
                               "total_timeout_ms: 30000}\n");
    std::ofstream(r.config) << y;
  }
  ASSERT_TRUE(t.start_world(&err)) << err;
  for (const auto& r : t.plan.robots) ASSERT_GT(t.start_robot(r, r.log, &err), 0) << err;
  ASSERT_TRUE(wait_until([&] { return t.world_running(); }, 120s)) << slurp(t.plan.world_log);
  {
    drivers::SteadyClock clock;
    auto link = tools::open_operator_link({t.opt.team_domain, t.plan.cyclonedds, t.opt.team_file}, tools::kOperatorId, clock);
    ASSERT_EQ(tools::send_mission(*link, t.plan.instruction, t.plan.leader, 1, 30s), 1);
  }
  ASSERT_TRUE(wait_until([&] { return !t.procs.running(t.world); }, 240s))
      << "the world did not end:\n" << slurp(t.plan.world_log);
  const std::string report = t.opt.out_dir + "/report.json";
  ASSERT_TRUE(fs::exists(report)) << slurp(t.plan.world_log);
  const json r = json::parse(slurp(report));
  const auto st = server->stats();
  std::printf("[vlm] report: calls %s, prompt tokens %s, completion tokens %s, retries %s; server: %llu requests, "
              "%llu HTTP 500, %llu images (%llu JPEG, %llu undecodable)\n",
              r["vlm_calls"].dump().c_str(), r["vlm_prompt_tokens"].dump().c_str(),
              r["vlm_completion_tokens"].dump().c_str(), r["vlm_retries"].dump().c_str(),
              static_cast<unsigned long long>(st.requests), static_cast<unsigned long long>(st.faults_http500),
              static_cast<unsigned long long>(st.images), static_cast<unsigned long long>(st.jpeg_images),
              static_cast<unsigned long long>(st.undecodable_images));

  const std::string id = std::to_string(t.plan.robots.front().id);
  ASSERT_TRUE(r.contains("vlm_prompt_tokens")) << r.dump(2).substr(0, 2000);
  EXPECT_GT(r["vlm_calls"][id].get<uint64_t>(), 0u);
  EXPECT_GT(r["vlm_prompt_tokens"][id].get<uint64_t>(), 0u);
  EXPECT_GT(r["vlm_completion_tokens"][id].get<uint64_t>(), 0u);
  EXPECT_GT(r["vlm_retries"][id].get<uint64_t>(), 0u);
  // Retried 500s of answered calls; a call still open or cancelled at the end may hold more.
  EXPECT_LE(r["vlm_retries"][id].get<uint64_t>(), st.faults_http500);
  EXPECT_EQ(r["vlm_fallbacks"][id].get<uint64_t>(), 0u) << "max_retries 8 gives no 500 up";
  // The daemon's own last status says the same.
  EXPECT_EQ(r["robot_status"][id]["vlm_prompt_tokens"], r["vlm_prompt_tokens"][id]);
  EXPECT_EQ(r["robot_status"][id]["vlm_retries"], r["vlm_retries"][id]);
  // image_format: jpeg reached the client, and the server read the photos.
  EXPECT_GT(st.images, 0u);
  EXPECT_EQ(st.jpeg_images, st.images);
  EXPECT_EQ(st.undecodable_images, 0u);
}

}  // namespace
}  // namespace dvlc::test
